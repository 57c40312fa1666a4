// RapidCheck generator of random finite MDPs with Gibbs policies (verify/random_mdp.h):
// RapidCheck draws the sizes, γ and a 64-bit seed; the MDP comes from natgrad's own stream of
// that seed, so a failing case is replayed exactly by RapidCheck's `reproduce=`.
#ifndef NATGRAD_PROPERTIES_SUPPORT_MDP_GENERATORS_H_
#define NATGRAD_PROPERTIES_SUPPORT_MDP_GENERATORS_H_

#include <cstdint>

#include <rapidcheck.h>

#include "natgrad/verify/random_mdp.h"

namespace natgrad::properties {

// 1–24 states, 2–4 actions, 1–4 features, γ ∈ {0.5, 0.9, 0.95}.
inline rc::Gen<verify::RandomMdp> GenRandomMdp() {
  return rc::gen::apply(
      [](int states, int actions, int features, double gamma, std::uint64_t seed) {
        RandomEngine engine = RandomStream(seed, 0);
        return verify::DrawRandomMdp(
            {.states = states, .actions = actions, .features = features, .gamma = gamma}, engine);
      },
      rc::gen::inRange(1, 25), rc::gen::inRange(2, 5), rc::gen::inRange(1, 5),
      rc::gen::element(0.5, 0.9, 0.95), rc::gen::arbitrary<std::uint64_t>());
}

}  // namespace natgrad::properties

#endif  // NATGRAD_PROPERTIES_SUPPORT_MDP_GENERATORS_H_
