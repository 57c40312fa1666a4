// RapidCheck generators of LQ problems, valid by construction (verify/random_lq_problem.h:
// spectral scaling of the closed loop, SPD matrices as LLᵀ + εI, μ_0 ≠ 0). RapidCheck draws
// the sizes, γ, the radius and a 64-bit seed; the matrices come from natgrad's own stream of
// that seed, so a failing case is replayed exactly by RapidCheck's `reproduce=`.
#ifndef NATGRAD_PROPERTIES_SUPPORT_LQ_GENERATORS_H_
#define NATGRAD_PROPERTIES_SUPPORT_LQ_GENERATORS_H_

#include <cstdint>
#include <ostream>

#include <rapidcheck.h>

#include "natgrad/verify/random_lq_problem.h"

namespace natgrad::properties {

struct LqCase {
  verify::RandomLqOptions options;
  std::uint64_t seed;

  verify::RandomLqProblem Draw() const {
    RandomEngine engine = RandomStream(seed, 0);
    return verify::DrawRandomLqProblem(options, engine);
  }
};

inline std::ostream& operator<<(std::ostream& out, const LqCase& c) {
  return out << "LqCase{n=" << c.options.state_dim << " m=" << c.options.action_dim
             << " gamma=" << c.options.gamma << " radius=" << c.options.discounted_radius
             << " seed=" << c.seed << "}";
}

// n ∈ [1, max_state], m ∈ [1, max_action], γ ∈ {0.3, 0.6, 0.9, 0.95, 0.99},
// √γ·ρ(A_K) ∈ {0.2, 0.5, 0.8, 0.9}.
inline rc::Gen<LqCase> GenLqCase(int max_state = 5, int max_action = 3) {
  return rc::gen::apply(
      [](int n, int m, double gamma, double radius, std::uint64_t seed) {
        LqCase c{};
        c.options.state_dim = n;
        c.options.action_dim = m;
        c.options.gamma = gamma;
        c.options.discounted_radius = radius;
        c.seed = seed;
        return c;
      },
      rc::gen::inRange(1, max_state + 1), rc::gen::inRange(1, max_action + 1),
      rc::gen::element(0.3, 0.6, 0.9, 0.95, 0.99), rc::gen::element(0.2, 0.5, 0.8, 0.9),
      rc::gen::arbitrary<std::uint64_t>());
}

}  // namespace natgrad::properties

#endif  // NATGRAD_PROPERTIES_SUPPORT_LQ_GENERATORS_H_
