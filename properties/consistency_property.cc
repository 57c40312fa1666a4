// LSTD-Q(λ) is exact on generated problems once its statistics determine the solution, when
// the transitions are deterministic (section 3.2: "exact for deterministic … state
// transitions and arbitrary stochastic policies").
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/rollout/transition_stream.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

RC_GTEST_PROP(Consistency, LstdqIsExactForDeterministicTransitions, ()) {
  // A stable closed loop, ρ(A + BK) ≤ 0.8: with ρ > 1 (allowed for γ < 1) 20 steps grow the
  // quadratic features by up to 10⁶ and A's condition number beyond what LU can certify.
  // √γ·ρ ≤ 0.4 with γ ≥ 0.3 gives ρ ≤ 0.73.
  const verify::LqCase p = *GenDiscountableLq(4, 1, {0.4, 0.2});
  const LinearQuadraticSystem& s = p.system;
  const LinearQuadraticSystem deterministic =
      s.WithTransitionNoise(Eigen::MatrixXd::Zero(s.state_dim(), s.state_dim()));
  const reference::DiscountedLqReference ref(deterministic, p.policy);
  const double lambda = *rc::gen::element(0.0, 0.5, 1.0);
  LstdqCritic critic(QuadraticFeatureCount(s.state_dim()), p.policy.ParameterCount(),
                     {.gamma = s.gamma(), .lambda = lambda});
  // Restart from p(x_0) every 20 steps so that the states stay excited.
  for (std::uint64_t episode = 0; episode < 100; ++episode) {
    TransitionStream fresh(deterministic, nullptr, RandomSeed{p.seed, 2 + episode});
    for (int t = 0; t < 20; ++t) {
      const Transition tr = fresh.Next(p.policy);
      critic.Update(QuadraticFeatures(tr.x), p.policy.Score(tr.x, tr.u), tr.cost,
                    QuadraticFeatures(tr.x_next));
    }
    critic.ResetTrace();
  }
  RC_ASSERT(critic.solved());
  const Eigen::VectorXd w = ref.CompatibleWeights();
  RC_ASSERT((critic.w() - w).norm() <= 1e-5 * w.norm());
}

}  // namespace
}  // namespace natgrad::properties
