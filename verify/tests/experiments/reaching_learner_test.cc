// eNAC and episodic REINFORCE on a seven-DOF reach (section 4.2): the paper's claims as
// regression tests at a fixed seed (docs/dmp.md has the measured figures), and reproducibility.
#include "natgrad/dmp/reaching_learner.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <omp.h>

#include "app/experiments/reaching_experiment.h"
#include "support/refusal.h"

namespace natgrad::app {
namespace reaching_learner_test {

constexpr std::uint64_t kSeed = 7;
constexpr int kRuns = 10;

// One joint displacement per DOF (rad), exploration σ = 3·|g − y_0| on the forcing term.
std::vector<ReachingTask> SevenDofReach() {
  const DmpConstants c;
  const MovementPrimitive dmp(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100);
  std::vector<ReachingTask> dofs;
  for (double d : {0.6, 0.3, -0.4, 0.9, 0.2, -0.3, 0.1}) {
    dofs.emplace_back(dmp, 0.0, d, ReachingCostWeights{}, ForcingExploration::kFeatureSpan,
                      3.0 * std::abs(d));
  }
  return dofs;
}

TEST(ReachingLearner, EnacReachesLowCostInUnder100TrialsAndConvergesBy400) {
  const ReachingExperiment e =
      RunReachingExperiment(SevenDofReach(), EpisodicMethod::kEnac,
                            {.trials = 400, .episodes_per_update = 15}, kSeed, kRuns);
  ASSERT_TRUE(e.median_trials_to_low_cost.has_value());
  ASSERT_TRUE(e.median_trials_to_converged.has_value());
  EXPECT_LT(*e.median_trials_to_low_cost, 100);   // measured 60
  EXPECT_LE(*e.median_trials_to_converged, 400);  // measured 150
}

TEST(ReachingLearner, ReinforceNeedsOverFiveTimesAsManyTrials) {
  // eNAC's median to low cost is 60 trials; REINFORCE with its best stable step of a grid
  // (α = 30) has not got there by 1000 (measured: 34 % of the gap left at 1000 trials, 25 %
  // at 6000).
  const ReachingExperiment e = RunReachingExperiment(
      SevenDofReach(), EpisodicMethod::kReinforce,
      {.trials = 1000, .episodes_per_update = 15, .step = 30.0}, kSeed, kRuns);
  EXPECT_FALSE(e.median_trials_to_low_cost.has_value());
  for (const ReachingRun& run : e.runs) {
    EXPECT_LT(run.trace.back().cost, run.trace.front().cost);  // it does learn, slowly
  }
}

TEST(ReachingLearner, OneSeedGivesTheSameRunsWhateverTheThreadCount) {
  const auto runs = [](int threads) {
    omp_set_num_threads(threads);
    return RunReachingExperiment(SevenDofReach(), EpisodicMethod::kEnac, {.trials = 60}, kSeed, 4)
        .runs;
  };
  const std::vector<ReachingRun> one = runs(1), two = runs(2);
  for (int r = 0; r < 4; ++r) {
    ASSERT_EQ(one[r].trace.size(), two[r].trace.size());
    for (std::size_t i = 0; i < one[r].trace.size(); ++i) {
      EXPECT_EQ(one[r].trace[i].cost, two[r].trace[i].cost);
    }
  }
}

TEST(ReachingLearner, DivergingStepsEndTheRunAndSaySo) {
  // α far beyond REINFORCE's stability bound 2/λ_max(H) ≈ 72.
  const ReachingRun run = LearnReaching(SevenDofReach(), EpisodicMethod::kReinforce,
                                        {.trials = 3000, .step = 1e4}, RandomSeed{kSeed, 0});
  EXPECT_EQ(run.termination, ReachingTermination::kDiverged);
  EXPECT_GT(run.trace.back().cost, 1e6 * run.trace.front().cost);
  EXPECT_LT(run.trace.back().trials, 3000);
  EXPECT_NE(run.message.find("diverged"), std::string::npos) << run.message;
  EXPECT_NE(run.message.find("reduce the step 10000"), std::string::npos) << run.message;
}

TEST(ReachingLearner, RejectsBadOptionsWithTheRuleTheyBroke) {
  const std::vector<ReachingTask> dofs = SevenDofReach();
  EXPECT_THROW(LearnReaching({}, EpisodicMethod::kEnac, {}, RandomSeed{kSeed, 0}),
               std::invalid_argument);
  EXPECT_EQ(testing::RefusalOf([&] {
              LearnReaching(dofs, EpisodicMethod::kReinforce, {.episodes_per_update = 1},
                            RandomSeed{kSeed, 0});
            }),
            "episodes_per_update: must be >= 2, got 1");
  EXPECT_THROW(LearnReaching(dofs, EpisodicMethod::kEnac, {.step = -1.0}, RandomSeed{kSeed, 0}),
               std::invalid_argument);
  EXPECT_THROW(LearnReaching(dofs, EpisodicMethod::kEnac, {.beta = 1.5}, RandomSeed{kSeed, 0}),
               std::invalid_argument);
  EXPECT_THROW(RunReachingExperiment(dofs, EpisodicMethod::kEnac, {}, kSeed, 0),
               std::invalid_argument);
}

}  // namespace reaching_learner_test
}  // namespace natgrad::app
