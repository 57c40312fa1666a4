#include "natgrad/rollout/gaussian_vector.h"

#include <utility>

#include <Eigen/Eigenvalues>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

GaussianVector::GaussianVector(Eigen::VectorXd mean, const Eigen::MatrixXd& covariance)
    : mean_(std::move(mean)) {
  RequireShape("covariance", covariance, mean_.size(), mean_.size());
  RequirePositiveSemidefinite("covariance", covariance);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
  root_ = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() *
          eig.eigenvectors().transpose();
}

Eigen::VectorXd GaussianVector::Draw(RandomEngine& engine) const {
  return mean_ + root_ * StandardNormalVector(mean_.size(), engine);
}

}  // namespace natgrad
