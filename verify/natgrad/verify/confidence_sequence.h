// Anytime-valid confidence sequences for the mean μ of i.i.d. vectors x₁, x₂, … in r
// dimensions: regions C_n, one after every sample, with P(μ ∉ C_n for some n) ≤ q. Looking at
// every n and stopping at will costs nothing in q (no peeking penalty).
//
// Robbins' normal mixture. For x ~ N(μ, Σ), whitened sums S_n = Σ_{i≤n} Σ^{-1/2}(x_i − μ) make
// exp(λᵀS_n − n‖λ‖²/2) a martingale for every λ; averaged over λ ~ N(0, ρ²I) it is
//   E_n = (1 + nρ²)^{-r/2} · exp(ρ² ‖S_n‖² / (2(1 + nρ²))),
// a nonnegative martingale of mean 1, so by Ville's inequality P(sup_n E_n ≥ 1/q) ≤ q. With
// X²_n = ‖S_n‖²/n = n(x̄_n − μ)ᵀΣ⁻¹(x̄_n − μ), E_n < 1/q is
//   X²_n < u_n = (1 + 1/(nρ²))·(2 log(1/q) + r log(1 + nρ²)),
// an ellipsoid about x̄_n that shrinks like √(log n / n). ρ sets the n at which u_n is least;
// it is tuned to a planned n* from data independent of the sequence (a pilot).
//
// Σ is unknown: the sample covariance S_n of the sequence's own samples is put in its place,
// and u_n is widened by κ_n = T²-quantile / χ²-quantile at rate q (Hotelling's T² with n
// samples in r dimensions against χ²(r)), the fixed-n price of estimating Σ. The sequence is
// then exact for normal samples at each fixed n and valid as n grows for any finite-variance
// samples (the plug-in normal mixture of Waudby-Smith et al., "Time-uniform central limit
// theory and asymptotic confidence sequences", 2024); calibration_test measures its rates.
#ifndef NATGRAD_VERIFY_CONFIDENCE_SEQUENCE_H_
#define NATGRAD_VERIFY_CONFIDENCE_SEQUENCE_H_

#include <Eigen/Core>

namespace natgrad::verify {

class MixtureBoundary {
 public:
  // The boundary at rate q in r dimensions whose u_n is least at n = planned.
  // @throws std::invalid_argument unless q ∈ (0, 1), r ≥ 1 and planned ≥ 1.
  MixtureBoundary(double rate, Eigen::Index dimension, double planned);

  // u_n·κ_n: x̄_n lies outside the sequence at n samples when T²_n exceeds it (n > r).
  [[nodiscard]] double Threshold(long long n) const;
  // The least u_n over n (reached at the planned n, before κ): radius² · n / λ of the region
  // at its tightest.
  [[nodiscard]] double SmallestThreshold() const;
  // An anytime-valid p-value of "E[x] = m" from T²_n = n(x̄_n − m)ᵀS_n⁻¹(x̄_n − m): the q at
  // which this T² reaches Threshold(n); the least of these over the looks is valid however the
  // looks were chosen.
  [[nodiscard]] double PValue(double t2, long long n) const;

 private:
  double SmallSampleFactor(long long n) const;  // κ_n

  double rate_;
  double dimension_;
  double rho2_;  // ρ²
};

// Running mean and covariance of vectors added in order (Chan's pairwise update of a block's
// moments): the same bits for the same rows in the same order, however they were computed.
class RunningMoments {
 public:
  explicit RunningMoments(Eigen::Index dimension);
  void Add(const Eigen::MatrixXd& rows);  // one sample a row
  [[nodiscard]] long long count() const { return count_; }
  [[nodiscard]] const Eigen::VectorXd& mean() const { return mean_; }
  [[nodiscard]] Eigen::MatrixXd Covariance() const;  // with n − 1; needs count() ≥ 2
  // Per entry, the kurtosis m₄/m₂² of the samples so far (3 for normal samples).
  [[nodiscard]] Eigen::VectorXd Kurtosis() const;

 private:
  long long count_ = 0;
  Eigen::VectorXd mean_;
  Eigen::MatrixXd scatter_;  // Σ (x − x̄)(x − x̄)ᵀ
  // Σ (x − c)^p for p = 1 … 4 (columns), c the first block's mean: sums that add exactly.
  Eigen::VectorXd shift_;
  Eigen::MatrixXd power_sums_;
};

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_CONFIDENCE_SEQUENCE_H_
