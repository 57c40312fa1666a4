// Statistical assertions on the mean of a vector-valued estimator, with a stated false-failure
// rate α: the test rejects a correct estimator with probability α (exactly, for normal
// samples; asymptotically otherwise — calibration_test checks it).
//
//   Hotelling T² (unknown covariance):  T² = n (x̄ − μ)ᵀ S⁻¹ (x̄ − μ),
//     (n − d)/(d(n − 1))·T² ~ F(d, n − d) under H₀: E[x] = μ;
//   χ² (known covariance Σ of one sample):  X² = n (x̄ − μ)ᵀ Σ⁻¹ (x̄ − μ) ~ χ²(d).
//
// p-values come from Boost.Math's complements (never 1 − cdf, which loses the small tail).
#ifndef NATGRAD_VERIFY_MEAN_TESTS_H_
#define NATGRAD_VERIFY_MEAN_TESTS_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace natgrad::verify {

// The least p-value reported, 2⁻¹⁰²² ≈ 2.2e-308 (the least normal double): a p-value is an upper
// bound, and one that underflows is reported as this bound, printed "≤ 2.2e-308", never as 0.
inline constexpr double kLeastPValue = 0x1p-1022;

struct MeanTestResult {
  std::string test;            // "Hotelling T2" or "chi-square"
  Eigen::Index n = 0;          // samples
  Eigen::Index dimension = 0;  // d
  double statistic = 0.0;      // T² or X²
  double threshold = 0.0;      // the statistic's critical value at α
  double p_value = 1.0;
  double false_failure_rate = 0.0;  // α
  bool rejected = false;            // statistic > threshold, i.e. p < α
  Eigen::VectorXd mean, reference;
  // Per component, the bias that alone would reach the threshold (≈ 50 % power):
  // √(threshold·Var_k/n).
  Eigen::VectorXd detectable_bias;
  std::uint64_t seed = 0;  // filled in by the callers that draw the samples

  // Everything above on a few lines, for failure messages.
  std::string Describe() const;
};

// Rows of `samples` are independent draws. @throws std::invalid_argument if n ≤ d, the sizes
//   disagree, α ∉ (0, 1), or the sample covariance is singular (a component with zero
//   variance: test it for equality instead).
[[nodiscard]] MeanTestResult HotellingT2Test(const Eigen::MatrixXd& samples,
                                             const Eigen::VectorXd& reference,
                                             double false_failure_rate);

// The p-value of T² from n samples in d dimensions: T²·(n − d)/(d(n − 1)) ~ F(d, n − d); at least
// kLeastPValue.
[[nodiscard]] double HotellingPValue(double t2, double n, double d);

// @throws std::invalid_argument if the sizes disagree, α ∉ (0, 1) or Σ is not positive definite.
[[nodiscard]] MeanTestResult ChiSquareMeanTest(const Eigen::MatrixXd& samples,
                                               const Eigen::VectorXd& reference,
                                               const Eigen::MatrixXd& covariance,
                                               double false_failure_rate);

// One estimate fit for a mean test: `size` finite entries.
// @throws std::invalid_argument "<context>: the estimate has E entries, the target N" or
//   "<context>: entry <label> = v is not finite" (labels empty: "[k]").
void RequireEstimate(const Eigen::VectorXd& estimate, Eigen::Index size, const std::string& context,
                     const std::vector<std::string>& labels);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_MEAN_TESTS_H_
