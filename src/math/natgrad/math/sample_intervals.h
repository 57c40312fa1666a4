// Distribution-free confidence intervals for the summaries a report prints: the median of a
// sample, from its order statistics, and a share of successes, by Clopper and Pearson.
#ifndef NATGRAD_MATH_SAMPLE_INTERVALS_H_
#define NATGRAD_MATH_SAMPLE_INTERVALS_H_

#include <vector>

namespace natgrad {

struct Interval {
  double low, high;
};

// [x_(k), x_(n+1−k)] with the largest k whose coverage for the population median,
// 1 − 2·P(Bin(n, ½) < k), is at least `confidence` (NaN counted as +∞); the whole range
// (−∞ or +∞ at an end) when n is too small for any k ≥ 1.
// @throws std::invalid_argument if `values` is empty or confidence ∉ (0, 1).
Interval MedianInterval(std::vector<double> values, double confidence);

// Clopper–Pearson interval for p from `successes` of `trials` (exact, conservative).
// @throws std::invalid_argument unless 0 ≤ successes ≤ trials, trials ≥ 1 and
//   confidence ∈ (0, 1).
Interval ProportionInterval(int successes, int trials, double confidence);

}  // namespace natgrad

#endif  // NATGRAD_MATH_SAMPLE_INTERVALS_H_
