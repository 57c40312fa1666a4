#include "natgrad/verify/mean_tests.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <Eigen/LU>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <gtest/gtest.h>

#include "natgrad/rollout/random_stream.h"

namespace natgrad::verify {
namespace mean_tests_test {

// Provenance: five 2-vectors, by hand: x̄ = (1, 2), S = [2.5 1.25; 1.25 2.5] (n − 1 = 4).
Eigen::MatrixXd FiveSamples() {
  Eigen::MatrixXd X(5, 2);
  X << 0, 1, 1, 2, 2, 3, 3, 3, -1, 1;
  return X;
}

// `rows` standard-normal samples of `dims` entries (stream `seed`), the first entry shifted.
Eigen::MatrixXd ShiftedNormalSamples(std::uint64_t seed, int rows, int dims, double shift) {
  RandomEngine engine = RandomStream(seed, 0);
  Eigen::MatrixXd X(rows, dims);
  for (int i = 0; i < rows; ++i) X.row(i) = StandardNormalVector(dims, engine).transpose();
  X.col(0).array() += shift;
  return X;
}

TEST(MeanTests, HotellingStatisticAndPValueMatchTheirDefinitions) {
  const Eigen::MatrixXd X = FiveSamples();
  const Eigen::Vector2d mu(0, 0);
  const MeanTestResult r = HotellingT2Test(X, mu, 0.05);
  const Eigen::Vector2d mean = X.colwise().mean().transpose();
  const Eigen::MatrixXd centred = X.rowwise() - mean.transpose();
  const Eigen::Matrix2d S = centred.transpose() * centred / 4.0;
  const double T2 = 5.0 * mean.dot(S.inverse() * mean);
  EXPECT_NEAR(r.statistic, T2, 1e-12);
  // (n − d)/(d(n − 1))·T² = 3/8·T² ~ F(2, 3).
  const boost::math::fisher_f_distribution<double> f(2, 3);
  EXPECT_NEAR(r.p_value, boost::math::cdf(boost::math::complement(f, 3.0 / 8.0 * T2)), 1e-14);
  EXPECT_EQ(r.rejected, r.p_value < 0.05);
  EXPECT_EQ(r.rejected, r.statistic > r.threshold);
  EXPECT_NE(r.Describe().find("n = 5, d = 2"), std::string::npos);
}

TEST(MeanTests, ChiSquareUsesTheKnownCovariance) {
  const Eigen::MatrixXd X = FiveSamples();
  const Eigen::Matrix2d sigma = Eigen::Vector2d(4, 9).asDiagonal();
  const MeanTestResult r = ChiSquareMeanTest(X, Eigen::Vector2d(0, 0), sigma, 0.01);
  // X² = 5·(1²/4 + 2²/9) = 5·(0.25 + 0.4444…) = 3.4722…
  EXPECT_NEAR(r.statistic, 5.0 * (0.25 + 4.0 / 9.0), 1e-12);
  const boost::math::chi_squared_distribution<double> chi2(2);
  EXPECT_NEAR(r.p_value, boost::math::cdf(boost::math::complement(chi2, r.statistic)), 1e-15);
  EXPECT_NEAR(r.threshold, boost::math::quantile(boost::math::complement(chi2, 0.01)), 1e-12);
}

TEST(MeanTests, TinyPValuesSurviveThroughTheComplement) {
  // A 40-standard-error bias: 1 − cdf would round to 0, the complement does not.
  const MeanTestResult r =
      HotellingT2Test(ShiftedNormalSamples(111, 100, 3, 4.0), Eigen::Vector3d::Zero(), 1e-4);
  EXPECT_TRUE(r.rejected);
  EXPECT_GT(r.p_value, 0.0);
  EXPECT_LT(r.p_value, 1e-30);
}

TEST(MeanTests, APValuePastDoublePrecisionIsItsBoundNotZero) {
  // A 10⁴-standard-error bias: the F tail underflows to 0; the bound kLeastPValue stands for it.
  const MeanTestResult r =
      HotellingT2Test(ShiftedNormalSamples(112, 400, 2, 1e4), Eigen::Vector2d::Zero(), 1e-4);
  EXPECT_TRUE(r.rejected);
  EXPECT_EQ(r.p_value, kLeastPValue);
  EXPECT_EQ(HotellingPValue(1e300, 400, 2), kLeastPValue);
}

TEST(MeanTests, RefusesWhatTheyCannotTest) {
  EXPECT_THROW(HotellingT2Test(FiveSamples().topRows(2), Eigen::Vector2d::Zero(), 0.05),
               std::invalid_argument);  // n ≤ d
  EXPECT_THROW(HotellingT2Test(FiveSamples(), Eigen::Vector2d::Zero(), 1.5), std::invalid_argument);
  Eigen::MatrixXd constant = FiveSamples();
  constant.col(1).setConstant(2.0);
  EXPECT_THROW(HotellingT2Test(constant, Eigen::Vector2d::Zero(), 0.05), std::invalid_argument);
  EXPECT_THROW(
      ChiSquareMeanTest(FiveSamples(), Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero(), 0.05),
      std::invalid_argument);
}

}  // namespace mean_tests_test
}  // namespace natgrad::verify
