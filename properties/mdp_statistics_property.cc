// G = F in its trajectory form on generated random MDPs (section 3.1): the score of an
// episode's log density is ψ = Σ_t γ^t∇log π(a_t|s_t) (the transitions carry no θ), and
// E[ψψᵀ] = Σ_t γ^{2t}F_t with F_t = E_{s_t}[Σ_a π∇log π∇log πᵀ], because the cross terms
// E[ψ_tψ_uᵀ] (t < u) vanish: E[ψ_u | s_0, a_0, …, s_u] = 0. Tested by the harness, entries
// fixed by others (ψ confined to fewer directions than θ has) checked as relations; the power
// of the same test is shown on the three-state chain, where the score summed without its
// discount is rejected (mdp_estimators_test).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/sample_size.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

// 200 cases, one assertion each: 200 assertions share 5e-6 of the suite's budget.
const double kRate = verify::BonferroniRate(5e-6, 200);
constexpr int kBatches = 100, kEpisodesPerBatch = 10;

RC_GTEST_PROP(GEqualsF, TrajectoryScoreOuterProductOnRandomMdps, ()) {
  const verify::MdpCase r = *GenRandomMdp();
  const int horizon = *rc::gen::inRange(0, 15);
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  const MdpSampler sampler(r.mdp, r.policy);
  const reference::EpisodicMdpReference ref(r.mdp, r.policy, horizon);
  // The score summed with γ^t has eNAC's E[ψψᵀ] = Σ_t γ^{2t}F_t; summed plainly, the trajectory's
  // Fisher matrix F_N = Σ_t F_t (with γ = 1 the two coincide).
  const bool discounted = *rc::gen::arbitrary<bool>();
  const double gamma = discounted ? r.mdp.gamma() : 1.0;
  const Eigen::Index k = r.policy.ParameterCount();
  const verify::MeanTestResult result = verify::CheckSymmetricMeanOfBatches(
      [&](int b) {
        Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(k, k);
        for (int e = 0; e < kEpisodesPerBatch; ++e) {
          RandomEngine engine =
              RandomStream(seed, static_cast<std::uint64_t>(b) * kEpisodesPerBatch + e);
          const Eigen::VectorXd psi =
              DiscountedScoreSum(sampler.SampleEpisode(horizon, gamma, engine), gamma);
          mean += psi * psi.transpose() / kEpisodesPerBatch;
        }
        return mean;
      },
      discounted ? ref.EpisodicNacFisher() : ref.Fisher(), kBatches, kRate);
  RC_ASSERT(!result.rejected);
}

}  // namespace
}  // namespace natgrad::properties
