// Consistency verdicts (VerifyLimit, VerifyConsistent): estimators that converge without being
// unbiased. Table 2's eNAC w converges to (Σ_t γ^{2t}F_t)⁻¹Σ_t γ^{2t}∂_t J, and with γ < 1 that
// is not F_N⁻¹∇J_N: the check passes the first limit and fails the second (the negative control
// of a wrong limit). Table 1's LSTD-Q(λ) critic converges to the compatible weights
// (1 − γ)F⁻¹∇J; a critic run with another γ converges elsewhere and fails. Each verdict's
// false-failure rate is 1e-4 (plus the chance of an inconclusive pass, docs/verification.md).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/model/three_state_chain.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/refusal.h"
#include "support/tabular_critic.h"

namespace natgrad::verify {
namespace consistency_test {

VerdictOptions Options(std::vector<int> sizes) {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.batch_sizes = std::move(sizes);
  o.seed = SeedFromEnvironment(21);
  return o;
}

Eigen::VectorXd Enac(const EpisodeBatch& batch) {
  return EstimateEpisodicNac(batch.scored, batch.gamma, EnacBaseline::kConstant).w;
}

TEST(Consistency, EnacConvergesToItsLimitAndNotToTheNaturalGradient) {
  const Problem problem = testing::DoubleIntegrator();
  const ProblemTargets& t = problem.targets();
  // The two limits differ by more than twice δ, so the control has room to fail.
  ASSERT_GT((t.episodic_nac_limit - t.natural_gradient).norm(), 0.2 * t.episodic_nac_limit.norm());
  // At 20 episodes the remainder after extrapolation is out of sight (at 10 it showed as
  // z ≈ 2.4 over 5·10⁴ batches at one seed: a size to avoid at α = 1e-4).
  const VerdictOptions o = Options({20});
  const VerdictReport right = VerifyConsistent(&Enac, problem, t.episodic_nac_limit, o);
  EXPECT_EQ(right.verdict, Verdict::kPass) << right.Describe();
  EXPECT_EQ(right.statistic,
            "the extrapolated limit 2·ĝ(2n) − ĝ(n), n the episodes per batch below (3n a draw)");
  const VerdictReport wrong = VerifyConsistent(&Enac, problem, t.natural_gradient, o);
  EXPECT_EQ(wrong.verdict, Verdict::kFail) << wrong.Describe();
}

TEST(Consistency, ByDefaultARegressionGetsWellMoreEpisodesThanUnknowns) {
  // The mean's sizes {2, 20} gave eNAC (4 unknowns: w and the baseline) 2 episodes, and a
  // correct eNAC failed at p = 0. The limit's own default is 10(d + 1) = 40.
  const Problem problem = testing::DoubleIntegrator();
  const VerdictReport r =
      VerifyConsistent(&Enac, problem, problem.targets().episodic_nac_limit, Options({}));
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.Describe();
  ASSERT_EQ(r.sizes.size(), 1u);
  EXPECT_EQ(r.sizes[0].episodes_per_batch, 40);
}

TEST(Consistency, TheRichardsonPairRemovesEnacsSmallSampleBias) {
  // At 10 episodes eNAC's w is biased by O(1/10): tested as if unbiased, it fails against its
  // own limit at a budget where the extrapolated pair passes (above).
  const Problem problem = testing::DoubleIntegrator();
  VerdictOptions o = Options({10});
  const VerdictReport raw =
      VerifyExpectation(&Enac, problem, problem.targets().episodic_nac_limit, o);
  EXPECT_EQ(raw.verdict, Verdict::kFail) << raw.Describe();
}

// NAC's critic (Table 1) on n transitions of the three-state chain from its start
// distribution, LSTD-Q(0.9) with tabular value features and a given γ: the weights w.
Eigen::VectorXd LstdqWeights(double gamma, const FiniteMdp& mdp, const GibbsPolicy& policy,
                             RandomSeed seed, int transitions) {
  LstdqCritic critic(3, 3, {.gamma = gamma, .lambda = 0.9});
  RandomEngine engine = seed.Engine();
  testing::FeedTabularCritic(critic, MdpSampler(mdp, policy), policy, transitions, engine);
  return critic.w();
}

TEST(Consistency, NacsCriticConvergesToTheCompatibleWeights) {
  const FiniteMdp mdp = ThreeStateChain();
  const GibbsPolicy policy = ThreeStateChainPolicy(Eigen::Vector3d(0.3, -0.2, 0.5));
  const Eigen::VectorXd w = reference::FiniteMdpReference(mdp, policy).CompatibleWeights();
  const VerdictOptions o = Options({200, 800});
  const auto verdict = [&](double critic_gamma) {
    return VerifyLimit(
        [&](RandomSeed first, int n) { return LstdqWeights(critic_gamma, mdp, policy, first, n); },
        w, {"w[0]", "w[1]", "w[2]"}, o);
  };
  const VerdictReport right = verdict(mdp.gamma());
  EXPECT_EQ(right.verdict, Verdict::kPass) << right.Describe();
  const VerdictReport wrong = verdict(0.9);  // the MDP's γ is 0.95
  EXPECT_EQ(wrong.verdict, Verdict::kFail) << wrong.Describe();
}

TEST(Consistency, AnEmptyLimitIsRefusedWithTheReason) {
  const std::string error = testing::RefusalOf([] {
    (void)VerifyConsistent(&Enac, testing::DoubleIntegrator(), Eigen::VectorXd(), Options({10}));
  });
  EXPECT_NE(error.find("singular"), std::string::npos) << error;
}

}  // namespace consistency_test
}  // namespace natgrad::verify
