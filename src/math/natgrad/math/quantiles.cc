#include "natgrad/math/quantiles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace natgrad {

double Quantile(std::vector<double> values, double q, QuantileRule rule) {
  if (values.empty() || !(q >= 0.0 && q <= 1.0)) {
    throw std::invalid_argument("a quantile needs values and q in [0, 1], got " +
                                std::to_string(values.size()) +
                                " values, q = " + std::to_string(q));
  }
  for (double& v : values) {
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
  }
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const double fraction = position - static_cast<double>(below);
  if (rule == QuantileRule::kLower || fraction == 0.0) return values[below];
  const std::size_t above = std::min(below + 1, values.size() - 1);
  if (!std::isfinite(values[above])) return values[above];  // ∞ − ∞ would be NaN
  return values[below] + fraction * (values[above] - values[below]);
}

std::array<double, 3> Quartiles(const std::vector<double>& values) {
  return {Quantile(values, 0.25, QuantileRule::kLower), Quantile(values, 0.5, QuantileRule::kLower),
          Quantile(values, 0.75, QuantileRule::kLower)};
}

}  // namespace natgrad
