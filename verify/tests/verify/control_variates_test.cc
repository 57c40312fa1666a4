// The control-variate adjustment ĝ − B(h − E h): the mean is kept (a bias still fails), the
// variance falls by the share h explains, and controls that would explain the estimate
// exactly are left out rather than leave nothing to test.
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"

namespace natgrad::verify {
namespace control_variates_test {

// ĝ = 1 + 0.1·x + y and h = y, x and y independent N(0, 1): Var ĝ = 1.01, of which h explains
// 1/1.01 = 99.0 %; shifting ĝ by `bias` shifts its mean only.
BatchDraw Noisy(double bias) {
  return [bias](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    const Eigen::Vector2d z = StandardNormalVector(2, engine);
    return Eigen::Vector2d(1.0 + bias + 0.1 * z(0) + z(1), z(1)).eval();
  };
}

VerdictOptions Options(bool controls) {
  VerdictOptions o;
  o.batch_sizes = {1};
  o.control_variates = controls;
  o.seed = 4;
  return o;
}

VerdictOptions WithControls() {
  VerdictOptions o;
  o.control_variates = true;
  return o;
}

const ControlVariates kY{{"y (mean 0)"}, Eigen::VectorXd::Zero(1)};
const Eigen::VectorXd kOne = Eigen::VectorXd::Ones(1);

TEST(ControlVariates, RemoveTheVarianceTheyExplainAndKeepTheMean) {
  const VerdictReport with = VerifyMeanWithControls(Noisy(0.0), kY, kOne, {"g"}, Options(true));
  const VerdictReport without = VerifyMeanWithControls(Noisy(0.0), kY, kOne, {"g"}, Options(false));
  ASSERT_EQ(with.verdict, Verdict::kPass) << with.Describe();
  ASSERT_EQ(without.verdict, Verdict::kPass) << without.Describe();
  ASSERT_TRUE(with.sizes[0].controlled);
  EXPECT_FALSE(without.sizes[0].controlled);
  // 200 pilot draws fit B: the removed share is 99.0 % to within its sampling error (≈ 0.1 %).
  EXPECT_NEAR(with.sizes[0].variance_removed, 1.0 / 1.01, 0.005);
  EXPECT_EQ(with.control_variates, std::vector<std::string>{"y (mean 0)"});
  EXPECT_TRUE(without.control_variates.empty());
  // A hundredth of the variance: the pass comes at the first look (200 draws), without the
  // controls more than ten times later.
  EXPECT_LT(10 * with.sizes[0].batches, without.sizes[0].batches) << with.Describe() << "\n"
                                                                  << without.Describe();
  EXPECT_NE(with.Describe().find("(B fit on the pilot; variance removed: 1 per batch 98.808 %)"),
            std::string::npos)
      << with.Describe();
}

TEST(ControlVariates, LeaveABiasAsLargeAsItWas) {
  // A bias of 0.1, twice δ: the remaining standard deviation per draw is 0.1, so the bias fails
  // within a few hundred draws with the controls and needs ten times as many without them.
  const VerdictReport with = VerifyMeanWithControls(Noisy(0.1), kY, kOne, {"g"}, Options(true));
  const VerdictReport without = VerifyMeanWithControls(Noisy(0.1), kY, kOne, {"g"}, Options(false));
  ASSERT_EQ(with.verdict, Verdict::kFail) << with.Describe();
  ASSERT_EQ(without.verdict, Verdict::kFail) << without.Describe();
  // Its mean, 1.1, to within the standard error of ≥ 200 draws of s.d. 0.1 (five of them).
  EXPECT_NEAR(with.sizes[0].mean(0), 1.1, 0.035) << with.Describe();
  EXPECT_LT(with.sizes[0].batches, without.sizes[0].batches);
}

TEST(ControlVariates, ThatExplainTheEstimateExactlyAreLeftOut) {
  // ĝ = 1 + y against h = y: ĝ − B(h − E h) would be the constant 1, which proves nothing.
  const BatchDraw exact = [](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    const double y = StandardNormalVector(1, engine)(0);
    return Eigen::Vector2d(1.0 + y, y).eval();
  };
  const VerdictReport r = VerifyMeanWithControls(exact, kY, kOne, {"g"}, Options(true));
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.Describe();
  for (const SizeVerdict& v : r.sizes) EXPECT_FALSE(v.controlled) << r.Describe();
}

TEST(ControlVariates, OnAnLqProblemLeaveTheHandWrittenReinforceLittleVariance) {
  const VerdictReport r =
      VerifyUnbiased(testing::HandReinforce{}, testing::DoubleIntegrator(), WithControls());
  EXPECT_EQ(r.verdict, Verdict::kPass) << r.Describe();
  ASSERT_EQ(r.control_variates.size(), 7u);
  EXPECT_NE(r.control_variates[0].find("value control"), std::string::npos);
  for (const SizeVerdict& v : r.sizes) {
    EXPECT_TRUE(v.controlled);
    EXPECT_GT(v.variance_removed, 0.9) << r.Describe();
  }
}

TEST(ControlVariates, NeedFiniteMeans) {
  EXPECT_THROW(
      (void)VerifyMeanWithControls(Noisy(0.0), ControlVariates{}, kOne, {"g"}, Options(true)),
      std::invalid_argument);
}

}  // namespace control_variates_test
}  // namespace natgrad::verify
