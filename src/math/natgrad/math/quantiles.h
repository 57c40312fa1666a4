// Sample quantiles, the one routine of the library and its reports.
#ifndef NATGRAD_MATH_QUANTILES_H_
#define NATGRAD_MATH_QUANTILES_H_

#include <array>
#include <vector>

namespace natgrad {

enum class QuantileRule {
  kInterpolated,  // linear between the order statistics (Hyndman & Fan type 7)
  kLower,         // the order statistic at ⌊q(n − 1)⌋: always a value of the sample
};

// The q-quantile of `values`, NaN counted as +∞ (so "never reached" sorts last).
// @throws std::invalid_argument if `values` is empty or q ∉ [0, 1].
double Quantile(std::vector<double> values, double q,
                QuantileRule rule = QuantileRule::kInterpolated);

// The lower quartile, median and upper quartile by QuantileRule::kLower.
std::array<double, 3> Quartiles(const std::vector<double>& values);

}  // namespace natgrad

#endif  // NATGRAD_MATH_QUANTILES_H_
