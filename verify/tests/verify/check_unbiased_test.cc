// The harness against natgrad's own estimators, and its power: each family of test rejects a
// known bug at the fixed seed (negative controls). Seeds: NATGRAD_SEED overrides 121.
#include "natgrad/verify/check_unbiased.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/estimators/score_sums.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/sample_size.h"
#include "natgrad/verify/seed.h"
#include "support/fisher_estimates.h"
#include "support/refusal.h"

namespace natgrad::verify {
namespace check_unbiased_test {

// This file makes 5 assertions that a correct estimator passes; they share 1e-4 of the
// suite's budget (kSuiteFalseFailureRate = 1e-3), 2e-5 each.
const double kRate = BonferroniRate(1e-4, 5);

EpisodicLqProblem Problem() {
  // Provenance: a random 3-state, 1-action system (radius 0.8, γ = 0.9, μ_0 ≠ 0), N = 10.
  RandomEngine engine = RandomStream(120, 0);
  RandomLqProblem p = DrawRandomLqProblem({.state_dim = 3, .action_dim = 1, .gamma = 0.9}, engine);
  return {std::move(p.system), std::move(p.policy), 10};
}

UnbiasedCheckOptions Options() {
  return {.batches = 200,
          .episodes_per_batch = 20,
          .false_failure_rate = kRate,
          .seed = verify::SeedFromEnvironment(121)};
}

// GPOMDP as natgrad implements it, and with the cost-to-go off by one step: the score sum up
// to t paired with c_{t+1} instead of c_t (the bug of negative control 2).
Eigen::VectorXd ShiftedGpomdp(const std::vector<Episode>& episodes,
                              const GaussianLinearPolicy& policy, double gamma) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(policy.ParameterCount());
  for (const EpisodeScores& s : ScoreEpisodes(episodes, policy, gamma)) {
    Eigen::VectorXd running = Eigen::VectorXd::Zero(policy.ParameterCount());
    for (Eigen::Index t = 0; t + 1 < s.discounted_costs.size(); ++t) {
      running += s.scores.col(t);
      g += running * s.discounted_costs(t + 1);
    }
  }
  return g / static_cast<double>(episodes.size());
}

TEST(CheckUnbiased, AcceptsReinforceAndGpomdp) {
  const EpisodicLqProblem problem = Problem();
  for (Baseline b : {Baseline::kNone, Baseline::kOptimal}) {
    const MeanTestResult reinforce =
        CheckUnbiased([b](const auto& e, const auto& p,
                          double g) { return EstimateReinforce(e, p, g, b).gradient; },
                      problem, Options());
    EXPECT_FALSE(reinforce.rejected) << reinforce.Describe();
  }
  const MeanTestResult gpomdp =
      CheckUnbiased([](const auto& e, const auto& p,
                       double g) { return EstimateGpomdp(e, p, g, Baseline::kOptimal).gradient; },
                    problem, Options());
  EXPECT_FALSE(gpomdp.rejected) << gpomdp.Describe();
}

TEST(CheckUnbiased, AcceptsTheSummedPointFisher) {
  const MeanTestResult r = CheckFisherUnbiased(&testing::SummedPointFisher, Problem(), Options());
  EXPECT_FALSE(r.rejected) << r.Describe();
}

TEST(CheckUnbiased, NegativeControlMissingDiscount) {
  const MeanTestResult r =
      CheckUnbiased([](const auto& e, const auto& p,
                       double) { return EstimateGpomdp(e, p, 1.0, Baseline::kOptimal).gradient; },
                    Problem(), Options());
  EXPECT_TRUE(r.rejected) << r.Describe();
}

TEST(CheckUnbiased, NegativeControlCostToGoOffByOneStep) {
  const MeanTestResult r = CheckUnbiased(&ShiftedGpomdp, Problem(), Options());
  EXPECT_TRUE(r.rejected) << r.Describe();
}

TEST(CheckUnbiased, NegativeControlWrongSignOfTheEtaScore) {
  // Flipping ∂log π/∂η flips the η component of every likelihood-ratio term.
  const MeanTestResult r = CheckUnbiased(
      [](const auto& e, const auto& p, double g) {
        Eigen::VectorXd estimate = EstimateReinforce(e, p, g, Baseline::kOptimal).gradient;
        estimate(p.EtaIndex(0)) *= -1.0;
        return estimate;
      },
      Problem(), Options());
  EXPECT_TRUE(r.rejected) << r.Describe();
}

TEST(CheckUnbiased, NegativeControlFisherFromTheOuterProductOfSums) {
  const MeanTestResult r =
      CheckFisherUnbiased(&testing::OuterProductOfStateSums, Problem(), Options());
  EXPECT_TRUE(r.rejected) << r.Describe();
}

TEST(CheckMeanOfBatches, NamesTheBatchAndTheEntryOfABadEstimate) {
  const auto message = [](const BatchEstimate& estimate) {
    return testing::RefusalOf(
        [&] { (void)CheckMeanOfBatches(estimate, Eigen::VectorXd::Zero(3), 10, 1e-4); });
  };
  EXPECT_EQ(message([](int b) {
              return Eigen::VectorXd(Eigen::Vector3d(1, b == 4 ? std::nan("") : 0.0, 2));
            }),
            "batch 4: entry [1] = nan is not finite");
  EXPECT_EQ(message([](int) { return Eigen::VectorXd(Eigen::Vector2d(1, 2)); }),
            "batch 0: the estimate has 2 entries, the target 3");
}

TEST(CheckEstimateMean, RejectsEnacsStatisticAgainstTheVanillaGradient) {
  // Power of the enac_statistics property: eNAC's E[ψR] weights step t by γ^{2t}, ∇J_N by γ^t;
  // at γ = 0.9 over 11 steps the harness tells them apart (the property accepts the right one).
  const EpisodicLqProblem problem = Problem();
  const reference::FiniteHorizonLqReference ref(problem.system, problem.policy, problem.horizon);
  const auto psi_times_return = [](const std::vector<Episode>& episodes,
                                   const GaussianLinearPolicy& policy, double gamma) {
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(policy.ParameterCount());
    for (const EpisodeScores& s : ScoreEpisodes(episodes, policy, gamma)) {
      mean += DiscountedScoreSum(s, gamma) * s.discounted_costs.sum() /
              static_cast<double>(episodes.size());
    }
    return mean;
  };
  const MeanTestResult control =
      CheckEstimateMean(psi_times_return, problem, ref.Gradient(), Options());
  EXPECT_TRUE(control.rejected) << control.Describe();
}

}  // namespace check_unbiased_test
}  // namespace natgrad::verify
