// REINFORCE and GPOMDP (eq. 12, with and without the optimal baseline) are unbiased on every
// problem family the generators make (natgrad/verify/rapidcheck/), eNAC's w (Table 2) converges
// to its limit, and the trajectory score's outer product is the Fisher matrix F_N (section
// 3.1): each case is a verdict of the harness at the property's rate split over the cases; a
// "fail" anywhere fails the property.
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/rapidcheck/verdict_property.h"
#include "support/failure_of.h"

namespace natgrad::verify {
namespace {

// Six properties share 1e-4 of the suite's budget (docs/verification.md); 5 000 episodes a
// case in batches of 10 (most LQ cases are inconclusive at δ = 25 % on that budget, and the
// tags say so: the property's power is against larger biases, docs/verification.md).
const PropertyCheckOptions kOptions{.family_false_failure_rate = 1e-4 / 6,
                                    .batch_sizes = {10},
                                    .pilot_batches = 50,
                                    .max_episodes_per_case = 5000};

// The truncating families' horizon: shift ≤ 1e-3‖∇J‖, 0.4 % of the tolerance.
constexpr double kTruncation = 1e-3;

// Drawn as a bool, which RapidCheck prints.
Baseline PickBaseline() {
  const bool optimal = *rc::gen::arbitrary<bool>();
  return optimal ? Baseline::kOptimal : Baseline::kNone;
}

BatchEstimator Reinforce(Baseline baseline) {
  return
      [baseline](const EpisodeBatch& b) { return EstimateReinforce(b.scored, baseline).gradient; };
}
BatchEstimator Gpomdp(Baseline baseline) {
  return [baseline](const EpisodeBatch& b) { return EstimateGpomdp(b.scored, baseline).gradient; };
}

RC_GTEST_PROP(Estimators, ReinforceIsUnbiasedOnFiniteHorizonLq, (const LqCase& c)) {
  RequireUnbiased(Reinforce(PickBaseline()), c, kOptions);
}

RC_GTEST_PROP(Estimators, GpomdpIsUnbiasedOnTruncatedDiscountedLq, ()) {
  const LqCase c = *GenLqCase({.kind = HorizonKind::kDiscounted,
                               .max_state_dim = 3,
                               .gammas = {0.5, 0.8},
                               .truncation = kTruncation});
  RequireUnbiased(Gpomdp(PickBaseline()), c, kOptions);
}

RC_GTEST_PROP(Estimators, ReinforceIsUnbiasedOnFiniteMdps, (const MdpCase& c)) {
  RequireUnbiased(Reinforce(PickBaseline()), c, kOptions);
}

RC_GTEST_PROP(Estimators, GpomdpIsUnbiasedOnTruncatedDiscountedMdps, ()) {
  const MdpCase c = *GenMdpCase(
      {.kind = HorizonKind::kDiscounted, .gammas = {0.5, 0.8}, .truncation = kTruncation});
  RequireUnbiased(Gpomdp(PickBaseline()), c, kOptions);
}

RC_GTEST_PROP(EpisodicNac, IsConsistentForItsLimitOnFiniteMdps, (const MdpCase& c)) {
  // n = 20 episodes (each draw 3n): the O(1/n²) remainder of the regression's bias is far below
  // δ there (docs/verification.md, "Estimators that converge without being unbiased").
  PropertyCheckOptions options = kOptions;
  options.batch_sizes = {20};
  RequireConsistentWithEpisodicNac(
      [](const EpisodeBatch& b) {
        return EstimateEpisodicNac(b.scored, b.gamma, EnacBaseline::kConstant).w;
      },
      c, options);
}

RC_GTEST_PROP(GEqualsF, TrajectoryScoreOuterProductOnFiniteMdps, (const MdpCase& c)) {
  RequireFisher(
      [](const EpisodeBatch& b) {
        const Eigen::Index d = b.scored.front().scores.rows();
        Eigen::MatrixXd G = Eigen::MatrixXd::Zero(d, d);
        for (const EpisodeScores& e : b.scored) {
          const Eigen::VectorXd psi = e.scores.rowwise().sum();  // ∇log p(τ) = Σ_t ∇log π_t
          G += psi * psi.transpose();
        }
        return Eigen::MatrixXd(G / static_cast<double>(b.scored.size()));
      },
      c, kOptions);
}

// The negative control at the properties' budget: REINFORCE's gradient 50 % too long fails on
// both families (a bias of twice δ).
TEST(Estimators, TheirPropertiesRejectAGradientHalfAsLongAgain) {
  const BatchEstimator longer = [](const EpisodeBatch& b) {
    return Eigen::VectorXd(1.5 * EstimateReinforce(b.scored, Baseline::kOptimal).gradient);
  };
  EXPECT_NE(properties::FailureOf([&](const LqCase& c) {
              RequireUnbiased(longer, c, kOptions);
            }).description.find("verdict: fail"),
            std::string::npos);
  EXPECT_NE(properties::FailureOf([&](const MdpCase& c) {
              RequireUnbiased(longer, c, kOptions);
            }).description.find("verdict: fail"),
            std::string::npos);
}

}  // namespace
}  // namespace natgrad::verify
