#include "natgrad/model/linear_quadratic_system.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

LinearQuadraticSystem::LinearQuadraticSystem(Eigen::MatrixXd A, Eigen::MatrixXd B,
                                             Eigen::MatrixXd Q, Eigen::MatrixXd R,
                                             Eigen::MatrixXd Sigma0, Eigen::MatrixXd SigmaT,
                                             Eigen::VectorXd mu0, double gamma)
    : A_(std::move(A)),
      B_(std::move(B)),
      Q_(std::move(Q)),
      R_(std::move(R)),
      Sigma0_(std::move(Sigma0)),
      SigmaT_(std::move(SigmaT)),
      mu0_(std::move(mu0)),
      gamma_(gamma) {
  const Eigen::Index n = A_.rows();
  const Eigen::Index m = B_.cols();
  if (n < 1 || m < 1) {
    throw std::invalid_argument("A must be n×n and B n×m with n, m ≥ 1, got A " +
                                std::to_string(A_.rows()) + "x" + std::to_string(A_.cols()) +
                                " and B " + std::to_string(B_.rows()) + "x" + std::to_string(m));
  }
  RequireShape("A", A_, n, n);
  RequireShape("B", B_, n, m);
  RequireShape("Q", Q_, n, n);
  RequireShape("R", R_, m, m);
  RequireShape("Sigma0", Sigma0_, n, n);
  RequireShape("SigmaT", SigmaT_, n, n);
  RequireShape("mu0", mu0_, n, 1);
  RequireFinite("A", A_);
  RequireFinite("B", B_);
  RequireFinite("mu0", mu0_);
  RequirePositiveSemidefinite("Q", Q_);
  RequirePositiveDefinite("R", R_);
  RequirePositiveSemidefinite("Sigma0", Sigma0_);
  RequirePositiveSemidefinite("SigmaT", SigmaT_);
  if (!(gamma_ > 0.0 && gamma_ <= 1.0)) {
    throw std::invalid_argument("gamma must lie in (0, 1], got " + FormatNumber(gamma_));
  }
}

LinearQuadraticSystem LinearQuadraticSystem::WithGamma(double gamma) const {
  return LinearQuadraticSystem(A_, B_, Q_, R_, Sigma0_, SigmaT_, mu0_, gamma);
}

LinearQuadraticSystem LinearQuadraticSystem::WithTransitionNoise(Eigen::MatrixXd SigmaT) const {
  return LinearQuadraticSystem(A_, B_, Q_, R_, Sigma0_, std::move(SigmaT), mu0_, gamma_);
}

double LinearQuadraticSystem::Cost(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return x.dot(Q_ * x) + u.dot(R_ * u);
}

}  // namespace natgrad
