// Statistical checks of the reaching task's sampling and of eNAC and episodic REINFORCE on it,
// against the open-loop LQ reference (docs/dmp.md). Each assertion has false-failure rate 2e-5;
// each has a negative control that must be rejected. Default seed 4242, NATGRAD_SEED overrides.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/seed.h"

namespace natgrad {
namespace reaching_estimators_test {

constexpr double kFalseFailureRate = 2e-5;  // 6 assertions: 1.2e-4 of the suite's 1e-3
constexpr int kBatches = 200;
constexpr int kEpisodesPerBatch = 20;

std::uint64_t Seed() { return verify::SeedFromEnvironment(4242); }

Eigen::VectorXd HalfwayWeights(const reference::OpenLoopLqReference& ref) {
  return 0.5 * ref.Minimiser();
}

std::vector<EpisodeScores> Batch(const ReachingTask& task, const Eigen::VectorXd& w, int b) {
  std::vector<EpisodeScores> batch;
  for (int e = 0; e < kEpisodesPerBatch; ++e) {
    RandomEngine engine =
        RandomStream(Seed(), static_cast<std::uint64_t>(b) * kEpisodesPerBatch + e);
    batch.push_back(task.Sample(w, engine).scored);
  }
  return batch;
}

class ReachingEstimators : public ::testing::TestWithParam<ForcingExploration> {};

TEST_P(ReachingEstimators, MeanEpisodeCostIsTheClosedFormJ) {
  const ReachingTask task = UnitReach(GetParam());
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w = HalfwayWeights(ref);
  const auto cost = [&](int b) {
    Eigen::VectorXd c(1);
    c(0) = 0.0;
    for (const EpisodeScores& s : Batch(task, w, b)) c(0) += s.discounted_costs.sum();
    c(0) /= kEpisodesPerBatch;
    return c;
  };
  const verify::MeanTestResult ok = verify::CheckMeanOfBatches(
      cost, Eigen::VectorXd::Constant(1, ref.J(w)), kBatches, kFalseFailureRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  // Negative control: the noise-free cost leaves out what exploration adds.
  const verify::MeanTestResult control = verify::CheckMeanOfBatches(
      cost, Eigen::VectorXd::Constant(1, task.Cost(w)), kBatches, kFalseFailureRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

TEST_P(ReachingEstimators, ReinforceIsUnbiasedForTheVanillaGradient) {
  const ReachingTask task = UnitReach(GetParam());
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w = HalfwayWeights(ref);
  const auto estimate = [&](int b) {
    return EstimateReinforce(Batch(task, w, b), Baseline::kOptimal).gradient;
  };
  const verify::MeanTestResult ok =
      verify::CheckMeanOfBatches(estimate, ref.Gradient(w), kBatches, kFalseFailureRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  // Negative control: a gradient 25 % too long (a mis-scaled score, say).
  const verify::MeanTestResult control =
      verify::CheckMeanOfBatches(estimate, 1.25 * ref.Gradient(w), kBatches, kFalseFailureRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

TEST_P(ReachingEstimators, EpisodicNacIsUnbiasedForTheNaturalGradient) {
  // The return is quadratic in the Gaussian noise ξ and the score linear, so flipping every ξ
  // flips eNAC's w − F⁻¹∇J and keeps its law: eNAC is exactly unbiased here at any batch size.
  const ReachingTask task = UnitReach(GetParam());
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w = HalfwayWeights(ref);
  const auto estimate = [&](int b) {
    return EstimateEpisodicNac(Batch(task, w, b), 1.0, EnacBaseline::kConstant).w;
  };
  const verify::MeanTestResult ok =
      verify::CheckMeanOfBatches(estimate, ref.NaturalGradient(w), kBatches, kFalseFailureRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  // Negative control: the natural gradient at 0.55·w* instead of 0.5·w*.
  const verify::MeanTestResult control = verify::CheckMeanOfBatches(
      estimate, ref.NaturalGradient(1.1 * w), kBatches, kFalseFailureRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

INSTANTIATE_TEST_SUITE_P(Explorations, ReachingEstimators,
                         ::testing::Values(ForcingExploration::kPerStep,
                                           ForcingExploration::kFeatureSpan));

}  // namespace reaching_estimators_test
}  // namespace natgrad
