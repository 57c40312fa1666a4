// The control variates of natgrad's own episodes: the value control's mean is 0 (the
// advantage-weighted scores have mean ∇J_N on every family, and the advantage one step late
// fails), natgrad's REINFORCE and GPOMDP are the advantage-weighted scores plus the blocks
// (identities to round-off), and with them a correct estimator on the cart-pole passes at
// δ = 5 % within a few 10⁴ episodes while the same 10 % too long fails.
#include "natgrad/verify/episode_controls.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/verify/reaching_problem.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/matrix_expect.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace episode_controls_test {

constexpr double kRoundOff = 1e-9;  // sums of O(N·M) products, relative to the terms' size

// (1/M) Σ_e Σ_t γ^t A_t ∇log π_t, the advantages `lag` steps late (0: the statistic itself).
BatchDraw AdvantageWeightedScores(const Problem& problem, int lag) {
  return [&problem, lag](RandomSeed first, int episodes) {
    const EpisodeBatch batch = problem.Sample(first, episodes);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(problem.labels().size()));
    for (std::size_t e = 0; e < batch.scored.size(); ++e) {
      const Eigen::VectorXd a = problem.advantages()(batch.episodes[e]);
      const Eigen::MatrixXd& s = batch.scored[e].scores;
      const Eigen::Index T = a.size() - lag;
      sum += s.leftCols(T) * a.tail(T);
    }
    return Eigen::VectorXd(sum / episodes);
  };
}

std::vector<Problem> Families() {
  const RandomMdp episodic = testing::TenStateMdp(0.9), discounted = testing::TenStateMdp(0.6);
  return {testing::DoubleIntegrator(),
          Problem::DiscountedLq(testing::DoubleIntegratorSystem(0.6),
                                testing::DoubleIntegratorPolicy(), 20),
          Problem::EpisodicMdp(episodic.mdp, episodic.policy, 10),
          Problem::DiscountedMdp(discounted.mdp, discounted.policy, 20)};
}

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.control_variates = false;
  o.seed = SeedFromEnvironment(23);
  return o;
}

// E[Σ_t γ^t A_t ∇log π_t] = ∇J_N (the policy gradient theorem): the value control's mean is
// that of natgrad's GPOMDP less this, 0. Each verdict at α = 1e-4 (δ = 10 %).
TEST(ValueControl, TheAdvantageWeightedScoresHaveMeanTheGradientOnEveryFamily) {
  for (const Problem& problem : Families()) {
    ASSERT_TRUE(problem.advantages()) << problem.description();
    const Eigen::VectorXd target = problem.targets().gradient + problem.targets().truncation_bias;
    const VerdictReport right =
        VerifyMean(AdvantageWeightedScores(problem, 0), target, problem.labels(), Options());
    EXPECT_EQ(right.verdict, Verdict::kPass) << problem.description() << "\n" << right.Describe();
    // Negative control: each score weighted by the next step's advantage.
    const VerdictReport late =
        VerifyMean(AdvantageWeightedScores(problem, 1), target, problem.labels(), Options());
    EXPECT_EQ(late.verdict, Verdict::kFail) << problem.description() << "\n" << late.Describe();
  }
}

// natgrad's estimators are the advantage-weighted scores plus the blocks, to round-off:
// GPOMDP = Σ a_t s_t + value − GPOMDP's baseline term, REINFORCE adds the past costs and has
// its own baseline term; at M = 2 the leave-one-out baselines are the other episode's costs,
// so the baseline terms are the cross blocks.
TEST(EpisodeControls, SpanNatgradsEstimatorsUpToTheAdvantageWeightedScores) {
  const Problem problem = Families()[2];
  const std::vector<EpisodeControl> blocks = OfferedControls(problem);
  ASSERT_EQ(blocks.size(), 7u);
  const Eigen::Index d = static_cast<Eigen::Index>(problem.labels().size());
  for (int M : {2, 5}) {
    const EpisodeBatch batch = problem.Sample({5, 0}, M);
    const Eigen::VectorXd h = ControlValues(batch, problem, blocks);
    const auto block = [&](int k) { return h.segment(k * d, d); };
    const Eigen::VectorXd weighted = AdvantageWeightedScores(problem, 0)({5, 0}, M);
    const Eigen::VectorXd gpomdp = EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
    const Eigen::VectorXd reinforce = EstimateReinforce(batch.scored, Baseline::kOptimal).gradient;
    const double scale = gpomdp.norm() + reinforce.norm();
    EXPECT_MATRICES_NEAR(gpomdp, weighted + block(0) - block(3), kRoundOff * scale);
    EXPECT_MATRICES_NEAR(reinforce, weighted + block(0) + block(1) - block(4), kRoundOff * scale);
    if (M == 2) {
      EXPECT_MATRICES_NEAR(block(3), block(6), kRoundOff * scale);
      EXPECT_MATRICES_NEAR(block(4), block(5), kRoundOff * scale);
    }
  }
  // One episode has no pairs: those blocks are exactly 0, not round-off.
  const Eigen::VectorXd single = ControlValues(problem.Sample({5, 0}, 1), problem, blocks);
  EXPECT_TRUE(single.tail(4 * d).isZero(0.0)) << single.transpose();
}

TEST(EpisodeControls, ThePilotFitsAPrefixAndAUsersSamplerHasNone) {
  const Problem problem = testing::DoubleIntegrator();  // d = 3
  const std::vector<EpisodeControl> offered = OfferedControls(problem);
  EXPECT_EQ(PilotForControls(problem, offered), 10 * (7 * 3 + 1));
  const EpisodeControlSet set = FitControls(problem, offered, 100);  // 10(3k + 1) ≤ 100: k = 3
  ASSERT_EQ(set.blocks.size(), 3u);
  EXPECT_EQ(set.variates.means.size(), 9);
  EXPECT_TRUE(FitControls(problem, offered, 30).blocks.empty());
  EXPECT_TRUE(OfferedControls(problem.WithSampler([&](RandomSeed f, int n) {
                return problem.Sample(f, n);
              })).empty());
  const Problem reaching = ReachingProblem(UnitReach(), Eigen::VectorXd::Zero(10));
  EXPECT_EQ(OfferedControls(reaching),
            (std::vector<EpisodeControl>{EpisodeControl::kGpomdp, EpisodeControl::kScoreSums}));
}

// The cart-pole (N = 100, γ = 0.95, the centre policy; ‖∇J_N‖ = 4.05) at δ = 5 %: without these
// controls ~10⁹ episodes would be needed (docs/benchmarks.md). natgrad's GPOMDP and the
// hand-written REINFORCE (leave-one-out mean baseline) pass with a budget of 3·10⁵; the GPOMDP
// 10 % too long (bias 2δ) fails. α = 1e-4 each.
TEST(EpisodeControls, OnTheCartPoleACorrectEstimatorPassesAtFivePercent) {
  const Problem problem = Problem::FiniteHorizonLq(CartPole(), CartPoleCentrePolicy(), 100);
  VerdictOptions o;
  o.relative_tolerance = 0.05;
  o.max_episodes = 300'000;
  o.seed = SeedFromEnvironment(29);
  const auto gpomdp = [](const EpisodeBatch& b) {
    return EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
  };
  for (const BatchEstimator& estimator :
       std::vector<BatchEstimator>{gpomdp, testing::HandReinforce{}}) {
    const VerdictReport r = VerifyUnbiased(estimator, problem, o);
    EXPECT_EQ(r.verdict, Verdict::kPass) << r.Describe();
    for (const SizeVerdict& v : r.sizes) EXPECT_GT(v.variance_removed, 0.999) << r.Describe();
  }
  const VerdictReport longer = VerifyUnbiased(
      [&](const EpisodeBatch& b) { return Eigen::VectorXd(1.1 * gpomdp(b)); }, problem, o);
  EXPECT_EQ(longer.verdict, Verdict::kFail) << longer.Describe();
}

}  // namespace episode_controls_test
}  // namespace natgrad::verify
