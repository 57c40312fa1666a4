// Sample-size planning and the false-failure budget of a suite of statistical tests.
#ifndef NATGRAD_VERIFY_SAMPLE_SIZE_H_
#define NATGRAD_VERIFY_SAMPLE_SIZE_H_

#include <Eigen/Core>

namespace natgrad::verify {

// natgrad's statistical suite as a whole may fail a correct library at most this often; each
// assertion gets an even (Bonferroni) share.
inline constexpr double kSuiteFalseFailureRate = 1e-3;

// total/assertions. @throws std::invalid_argument unless total ∈ (0, 1) and assertions ≥ 1.
[[nodiscard]] double BonferroniRate(double total, int assertions);

// The power of Hotelling's T² at rate α with n samples of dimension d against a bias of
// noncentrality λ = n·δᵀΣ⁻¹δ (noncentral F, Boost.Math). @throws std::invalid_argument if n ≤ d.
[[nodiscard]] double HotellingPower(Eigen::Index n, Eigen::Index d, double noncentrality,
                                    double alpha);

// The smallest n whose T² at rate α detects the bias δ with probability ≥ power, given the
// covariance Σ of one sample from a pilot run. @throws std::invalid_argument if Σ is not
// positive definite, δ = 0, or no n ≤ 10⁹ suffices.
[[nodiscard]] Eigen::Index PlanHotellingSampleSize(const Eigen::MatrixXd& pilot_covariance,
                                                   const Eigen::VectorXd& bias, double alpha,
                                                   double power);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_SAMPLE_SIZE_H_
