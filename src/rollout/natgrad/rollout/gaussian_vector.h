// Draws from N(μ, Σ) for a symmetric positive semi-definite Σ, through the symmetric square
// root Σ^{1/2} = V diag(√λ) Vᵀ (defined for singular Σ, unlike a Cholesky factor).
#ifndef NATGRAD_ROLLOUT_GAUSSIAN_VECTOR_H_
#define NATGRAD_ROLLOUT_GAUSSIAN_VECTOR_H_

#include <Eigen/Core>

#include "natgrad/rollout/random_stream.h"

namespace natgrad {

class GaussianVector {
 public:
  // @throws std::invalid_argument if Σ is not square of μ's size or not symmetric positive
  //   semi-definite.
  GaussianVector(Eigen::VectorXd mean, const Eigen::MatrixXd& covariance);

  Eigen::VectorXd Draw(RandomEngine& engine) const;

 private:
  Eigen::VectorXd mean_;
  Eigen::MatrixXd root_;
};

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_GAUSSIAN_VECTOR_H_
