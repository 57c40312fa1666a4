// The maps θ ↦ (K, Σ) that libraries of the field use for a Gaussian linear policy, as
// ParameterisedGaussianPolicy at a θ. θ = [vec K (row-major, θ_{i·n+j} = K_ij); the
// covariance's own parameters], these being, for the m actions:
//
//   kFixed        none: Σ is given and frozen (a gain-only policy, MushroomRL's GaussianPolicy)
//   kStd          σ_i, Σ = diag(σ²) (MushroomRL's DiagonalGaussianPolicy; σ_i ≠ 0)
//   kLogStd       ρ_i = log σ_i (PyTorch's and Stable-Baselines3's log_std)
//   kSoftplusStd  σ_i = log(1 + exp(ρ_i))
//   kLogisticStd  σ_i = σ_min + 1/(1 + exp(η_i)): natgrad's GaussianLinearPolicy (section 4.1)
//   kCholesky     Σ = LLᵀ for L lower triangular, its m(m+1)/2 entries row by row
//                 (L_00, L_10, L_11, L_20, …); a full covariance
#ifndef NATGRAD_MODEL_GAUSSIAN_PARAMETERISATION_H_
#define NATGRAD_MODEL_GAUSSIAN_PARAMETERISATION_H_

#include <string>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/parameterised_gaussian_policy.h"

namespace natgrad {

enum class CovarianceParameters { kFixed, kStd, kLogStd, kSoftplusStd, kLogisticStd, kCholesky };

// "fixed", "std", "log_std", "softplus_std", "logistic_std", "cholesky"; and back.
// @throws std::invalid_argument naming the accepted names for any other name.
std::string CovarianceParametersName(CovarianceParameters kind);
CovarianceParameters ParseCovarianceParameters(const std::string& name);

struct GaussianParameterisation {
  Eigen::Index state_dim = 0, action_dim = 0;
  CovarianceParameters covariance = CovarianceParameters::kLogisticStd;
  Eigen::MatrixXd fixed_covariance;  // Σ for kFixed (m×m, positive definite)
  double sigma_min = 0.0;            // σ_min for kLogisticStd (> 0)

  // m·n plus 0, m, m, m, m or m(m+1)/2. @throws std::invalid_argument if n or m < 1 or the
  //   count overflows.
  Eigen::Index ParameterCount() const;
  // The policy at θ. @throws std::invalid_argument if θ's length is not ParameterCount(), an
  //   entry is not finite, or the covariance it gives is not positive definite (σ_i = 0,
  //   a singular L, a Σ for kFixed that is not m×m positive definite), or σ_min ≤ 0 for
  //   kLogisticStd.
  ParameterisedGaussianPolicy At(const Eigen::VectorXd& theta) const;
};

// natgrad's own policy in the general form (kLogisticStd at its θ): the same π_θ, score and
// Fisher matrix.
ParameterisedGaussianPolicy Parameterised(const GaussianLinearPolicy& policy);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_GAUSSIAN_PARAMETERISATION_H_
