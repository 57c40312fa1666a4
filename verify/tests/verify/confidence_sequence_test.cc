#include "natgrad/verify/confidence_sequence.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>

#include "natgrad/rollout/random_stream.h"

namespace natgrad::verify {
namespace confidence_sequence_test {

TEST(RunningMoments, BlocksOfAnySizeGiveTheDirectMeanAndCovariance) {
  RandomEngine engine = RandomStream(5, 0);
  Eigen::MatrixXd rows(101, 3);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    rows.row(i) = (StandardNormalVector(3, engine) + Eigen::Vector3d(1e3, -2.0, 0.5)).transpose();
  }
  RunningMoments moments(3);
  for (const auto& [start, count] : {std::pair{0, 1}, {1, 2}, {3, 60}, {63, 38}}) {
    moments.Add(rows.middleRows(start, count));
  }
  const Eigen::VectorXd mean = rows.colwise().mean().transpose();
  const Eigen::MatrixXd centred = rows.rowwise() - mean.transpose();
  const Eigen::MatrixXd covariance = centred.transpose() * centred / 100.0;
  EXPECT_EQ(moments.count(), 101);
  // Round-off of a few operations on values of 10³: 1e-12 relative.
  EXPECT_LT((moments.mean() - mean).norm(), 1e-12 * mean.norm());
  EXPECT_LT((moments.Covariance() - covariance).norm(), 1e-12 * covariance.norm());
  // The kurtosis m₄/m₂² from the centred rows directly (n, not n − 1, in both moments).
  for (Eigen::Index k = 0; k < 3; ++k) {
    const Eigen::ArrayXd c = centred.col(k).array();
    const double direct = (c.pow(4).mean()) / std::pow(c.square().mean(), 2);
    EXPECT_NEAR(moments.Kurtosis()(k), direct, 1e-9 * direct) << k;
  }
}

TEST(MixtureBoundary, ItsPValueMeetsTheRateExactlyAtTheThreshold) {
  const MixtureBoundary boundary(1e-4, 6, 5000.0);
  for (const long long n : {20LL, 200LL, 5000LL, 10'000'000LL}) {
    EXPECT_NEAR(boundary.PValue(boundary.Threshold(n), n), 1e-4, 1e-12) << n;
    EXPECT_GT(boundary.PValue(0.9 * boundary.Threshold(n), n), 1e-4) << n;
  }
  EXPECT_EQ(boundary.PValue(0.0, 100), 1.0);
}

TEST(MixtureBoundary, IsTightestAtThePlannedSizeAndWiderThanAFixedSizeQuantile) {
  // At 10⁶ samples κ_n is 1 to 1e-5: the threshold is the mixture's u_n, least at the plan.
  const double planned = 1e6;
  const MixtureBoundary boundary(0.05, 4, planned);
  const auto n = static_cast<long long>(planned);
  EXPECT_NEAR(boundary.Threshold(n), boundary.SmallestThreshold(), 1e-3);
  EXPECT_GT(boundary.Threshold(n / 4), boundary.Threshold(n));
  EXPECT_GT(boundary.Threshold(4 * n), boundary.Threshold(n));
  // The price of looking at every n: above the fixed-n χ²(4) quantile at 0.05 (9.49).
  const double fixed = boost::math::quantile(
      boost::math::complement(boost::math::chi_squared_distribution<double>(4), 0.05));
  EXPECT_GT(boundary.SmallestThreshold(), fixed);
  EXPECT_LT(boundary.SmallestThreshold(), 2.0 * fixed);
}

TEST(MixtureBoundary, RefusesRatesSizesAndTooFewSamplesByName) {
  EXPECT_THROW(MixtureBoundary(0.0, 2, 10.0), std::invalid_argument);
  EXPECT_THROW(MixtureBoundary(0.1, 0, 10.0), std::invalid_argument);
  EXPECT_THROW(MixtureBoundary(0.1, 2, 0.5), std::invalid_argument);
  const MixtureBoundary boundary(0.1, 3, 100.0);
  try {
    (void)boundary.Threshold(4);
    FAIL() << "4 samples in 3 dimensions accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("need more than 4 samples, got 4"), std::string::npos)
        << e.what();
  }
}

// Peeking at a growing sample: 1 000 sequences of 2-d normal samples (unknown covariance
// diag(1, 9), correlated 0.5), looked at after 20 samples and then every 25 % more up to
// 5 000, as the harness looks. The plug-in sequence at q = 0.1 must leave the mean at some look
// in at most 130 of 1 000 sequences (P(Binomial(1000, 0.1) > 130) = 7e-4: the false-failure
// rate of this test if the sequence's rate is q). Negative control: the fixed-n T² boundary
// (χ²(2) quantile at 0.1) applied at every look must cross far more often (> 250; its rate at
// one look is 0.1, and the looks compound).
TEST(MixtureBoundary, KeepsItsRateUnderPeekingWhereTheFixedSizeBoundaryDoesNot) {
  Eigen::Matrix2d covariance;
  covariance << 1.0, 1.5, 1.5, 9.0;
  const Eigen::Matrix2d root = covariance.llt().matrixL();
  const MixtureBoundary boundary(0.1, 2, 1000.0);
  const double fixed = boost::math::quantile(
      boost::math::complement(boost::math::chi_squared_distribution<double>(2), 0.1));
  int sequence_crossings = 0, fixed_crossings = 0;
  for (int s = 0; s < 1000; ++s) {
    RandomEngine engine = RandomStream(77, static_cast<std::uint64_t>(s));
    RunningMoments moments(2);
    bool sequence_crossed = false, fixed_crossed = false;
    for (long long look = 20; look <= 5000;
         look = std::max(look + 1, static_cast<long long>(std::ceil(1.25 * look)))) {
      Eigen::MatrixXd rows(look - moments.count(), 2);
      for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        rows.row(i) = (root * StandardNormalVector(2, engine)).transpose();
      }
      moments.Add(rows);
      const Eigen::VectorXd mean = moments.mean();
      const double t2 =
          static_cast<double>(look) * mean.dot(moments.Covariance().llt().solve(mean));
      sequence_crossed = sequence_crossed || t2 > boundary.Threshold(look);
      fixed_crossed = fixed_crossed || t2 > fixed;
    }
    sequence_crossings += sequence_crossed ? 1 : 0;
    fixed_crossings += fixed_crossed ? 1 : 0;
  }
  EXPECT_LE(sequence_crossings, 130);
  EXPECT_GT(fixed_crossings, 250);
  std::cout << "crossings in 1000 sequences: mixture " << sequence_crossings << ", fixed-size "
            << fixed_crossings << "\n";
}

}  // namespace confidence_sequence_test
}  // namespace natgrad::verify
