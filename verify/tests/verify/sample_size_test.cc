#include "natgrad/verify/sample_size.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad::verify {
namespace sample_size_test {

TEST(SampleSize, OneDimensionalPlanMatchesTheTTest) {
  // d = 1 makes T² the square of the two-sided t statistic. Provenance: the textbook
  // one-sample t-test plan for effect size δ/σ = 0.5, α = 0.05, power 0.8 needs n = 34.
  const Eigen::Index n = PlanHotellingSampleSize(Eigen::MatrixXd::Identity(1, 1),
                                                 Eigen::VectorXd::Constant(1, 0.5), 0.05, 0.8);
  EXPECT_EQ(n, 34);
  EXPECT_GE(HotellingPower(n, 1, n * 0.25, 0.05), 0.8);
  EXPECT_LT(HotellingPower(n - 1, 1, (n - 1) * 0.25, 0.05), 0.8);
}

TEST(SampleSize, PowerIsTheRateWithoutBiasAndGrowsWithIt) {
  EXPECT_DOUBLE_EQ(HotellingPower(50, 3, 0.0, 0.01), 0.01);
  EXPECT_LT(HotellingPower(50, 3, 5.0, 0.01), HotellingPower(50, 3, 20.0, 0.01));
}

TEST(SampleSize, BonferroniSplitsTheBudgetEvenly) {
  EXPECT_DOUBLE_EQ(BonferroniRate(kSuiteFalseFailureRate, 10), 1e-4);
  EXPECT_THROW((void)BonferroniRate(0.0, 3), std::invalid_argument);
  EXPECT_THROW((void)BonferroniRate(0.1, 0), std::invalid_argument);
}

TEST(SampleSize, RefusesAZeroBias) {
  EXPECT_THROW((void)PlanHotellingSampleSize(Eigen::MatrixXd::Identity(2, 2),
                                             Eigen::Vector2d::Zero(), 0.05, 0.8),
               std::invalid_argument);
}

}  // namespace sample_size_test
}  // namespace natgrad::verify
