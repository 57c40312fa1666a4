// The closed-form properties' problems: natgrad's public generators
// (natgrad/verify/rapidcheck/generators.h) with the families' targets computed by the
// properties themselves, so with γ < 1 throughout (the infinite-horizon references need it):
// n ≤ 5, m ≤ 3, γ ∈ {0.9, 0.3, 0.6, 0.95, 0.99}, √γ·ρ(A + BK) ∈ {0.5, 0.2, 0.8, 0.9}; and
// finite MDPs of up to 24 states, 4 actions and 4 features. Shrinking as the generators'.
#ifndef NATGRAD_PROPERTIES_SUPPORT_GENERATORS_H_
#define NATGRAD_PROPERTIES_SUPPORT_GENERATORS_H_

#include <vector>

#include <rapidcheck.h>

#include "natgrad/verify/rapidcheck/generators.h"

namespace natgrad::properties {

inline rc::Gen<verify::LqCase> GenDiscountableLq(int max_state = 5, int max_action = 3,
                                                 std::vector<double> radii = {0.5, 0.2, 0.8, 0.9},
                                                 std::vector<double> gammas = {0.9, 0.3, 0.6, 0.95,
                                                                               0.99}) {
  return verify::GenLqCase({.max_state_dim = max_state,
                            .max_action_dim = max_action,
                            .gammas = std::move(gammas),
                            .discounted_radii = std::move(radii)});
}

inline rc::Gen<verify::MdpCase> GenRandomMdp() {
  return verify::GenMdpCase({.max_states = 24, .max_actions = 4, .max_features = 4});
}

}  // namespace natgrad::properties

#endif  // NATGRAD_PROPERTIES_SUPPORT_GENERATORS_H_
