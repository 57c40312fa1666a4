#include "natgrad/math/sample_intervals.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace natgrad {
namespace sample_intervals_test {

// P(Bin(n, p) ≤ k) by direct summation in log space: a route independent of Boost.Math.
double BinomialCdf(int n, double p, int k) {
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) {
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                    i * std::log(p) + (n - i) * std::log1p(-p));
  }
  return sum;
}

std::vector<double> OneTo(int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  std::iota(v.begin(), v.end(), 1.0);
  return v;
}

TEST(MedianInterval, PicksTheOrderStatisticsOfTheBinomialRule) {
  // Values 1 … n, so the interval's ends are the ranks k and n + 1 − k. The rank is the
  // largest k with coverage 1 − 2P(Bin(n, ½) ≤ k − 1) ≥ 95 %: coverage at k holds, at k + 1
  // fails. Known points: 10th and 21st of 30, 40th and 61st of 100.
  for (const int n : {6, 9, 30, 60, 100, 301}) {
    const Interval i = MedianInterval(OneTo(n), 0.95);
    const int k = static_cast<int>(i.low);
    EXPECT_EQ(i.high, n + 1 - k) << n;
    EXPECT_GE(1.0 - 2.0 * BinomialCdf(n, 0.5, k - 1), 0.95) << n;
    EXPECT_LT(1.0 - 2.0 * BinomialCdf(n, 0.5, k), 0.95) << n;
  }
  EXPECT_EQ(MedianInterval(OneTo(30), 0.95).low, 10);
  EXPECT_EQ(MedianInterval(OneTo(100), 0.95).low, 40);
}

TEST(MedianInterval, IsUnboundedWhenTheSampleIsTooSmallAndSortsNanLast) {
  const Interval i = MedianInterval({3.0, 1.0, 2.0, 4.0, 5.0}, 0.95);  // coverage of k = 1: 94 %
  EXPECT_EQ(i.low, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(i.high, std::numeric_limits<double>::infinity());
  std::vector<double> v = OneTo(30);
  v[0] = std::nan("");  // counts as +∞: the values shift down by one rank
  EXPECT_EQ(MedianInterval(v, 0.95).low, 11);
  EXPECT_THROW(MedianInterval({}, 0.95), std::invalid_argument);
  EXPECT_THROW(MedianInterval({1.0}, 1.0), std::invalid_argument);
}

TEST(ProportionInterval, HasTheClopperPearsonTailsAtEachEnd) {
  // The defining equations: P(Bin(n, low) ≥ s) = 2.5 % and P(Bin(n, high) ≤ s) = 2.5 %,
  // checked by the independent summation to 1e-9.
  for (const auto& [s, n] : {std::pair{16, 40}, {1, 6}, {99, 100}, {5, 300}}) {
    const Interval i = ProportionInterval(s, n, 0.95);
    EXPECT_NEAR(1.0 - BinomialCdf(n, i.low, s - 1), 0.025, 1e-9) << s << "/" << n;
    EXPECT_NEAR(BinomialCdf(n, i.high, s), 0.025, 1e-9) << s << "/" << n;
  }
  // 0 of 40: [0, 1 − 0.025^(1/40)] = [0, 0.0881].
  const Interval none = ProportionInterval(0, 40, 0.95);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 1.0 - std::pow(0.025, 1.0 / 40.0), 1e-12);
  EXPECT_EQ(ProportionInterval(40, 40, 0.95).high, 1.0);
  EXPECT_THROW(ProportionInterval(3, 2, 0.95), std::invalid_argument);
  EXPECT_THROW(ProportionInterval(0, 0, 0.95), std::invalid_argument);
  EXPECT_THROW(ProportionInterval(1, 2, 0.0), std::invalid_argument);
}

}  // namespace sample_intervals_test
}  // namespace natgrad
