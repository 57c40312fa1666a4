#include "natgrad/math/sample_intervals.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/binomial.hpp>

namespace natgrad {
namespace {

void RequireConfidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("an interval's confidence must lie in (0, 1), got " +
                                std::to_string(confidence));
  }
}

}  // namespace

Interval MedianInterval(std::vector<double> values, double confidence) {
  if (values.empty()) throw std::invalid_argument("a median interval needs >= 1 value");
  RequireConfidence(confidence);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  for (double& v : values) v = std::isnan(v) ? kInfinity : v;
  std::sort(values.begin(), values.end());
  const auto n = static_cast<long long>(values.size());
  const boost::math::binomial_distribution<double> half(static_cast<double>(n), 0.5);
  long long k = 0;  // P(Bin < k) = cdf(k − 1)
  while (k + 1 <= n / 2 &&
         1.0 - 2.0 * boost::math::cdf(half, static_cast<double>(k)) >= confidence) {
    ++k;
  }
  if (k == 0) return {-kInfinity, kInfinity};
  return {values[static_cast<std::size_t>(k - 1)], values[static_cast<std::size_t>(n - k)]};
}

Interval ProportionInterval(int successes, int trials, double confidence) {
  if (trials < 1 || successes < 0 || successes > trials) {
    throw std::invalid_argument("a proportion interval needs 0 <= successes <= trials >= 1, got " +
                                std::to_string(successes) + " of " + std::to_string(trials));
  }
  RequireConfidence(confidence);
  const double tail = 0.5 * (1.0 - confidence);
  const double s = successes, f = trials - successes;
  const double low =
      successes == 0 ? 0.0
                     : boost::math::quantile(boost::math::beta_distribution<>(s, f + 1.0), tail);
  const double high =
      successes == trials
          ? 1.0
          : boost::math::quantile(boost::math::beta_distribution<>(s + 1.0, f), 1.0 - tail);
  return {low, high};
}

}  // namespace natgrad
