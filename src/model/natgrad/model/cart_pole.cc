#include "natgrad/model/cart_pole.h"

#include <cmath>
#include <stdexcept>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

LinearQuadraticSystem CartPole(double gamma) {
  constexpr double tau = kCartPoleTimeStep;
  Eigen::Matrix4d A;
  A << 1, tau, 0, 0, 0, 1, 0, 0, 0, 0, 1, tau, 0, 0, kCartPoleNu * tau, 1;
  Eigen::Vector4d b(0, tau, 0, kCartPoleNu * tau / kGravity);
  const Eigen::Matrix4d Q = Eigen::Vector4d(1.25, 1, 12, 0.25).asDiagonal();
  const Eigen::Matrix<double, 1, 1> R = Eigen::Matrix<double, 1, 1>::Constant(0.01);
  const Eigen::Matrix4d Sigma0 = Eigen::Vector4d::Constant(0.1).asDiagonal();
  return LinearQuadraticSystem(A, b, Q, R, Sigma0, 0.01 * Sigma0, Eigen::Vector4d::Zero(), gamma);
}

LinearQuadraticSystem CartPoleWithNoiseScale(double gamma, double noise_scale) {
  if (!(noise_scale >= 0.0)) {
    throw std::invalid_argument("cart-pole noise scale must be >= 0, got " +
                                FormatNumber(noise_scale));
  }
  const LinearQuadraticSystem paper = CartPole(gamma);
  return paper.WithTransitionNoise(noise_scale * paper.SigmaT());
}

GaussianLinearPolicy CartPoleCentrePolicy() {
  return GaussianLinearPolicy(Eigen::RowVector4d(10, 15, -90, -25), Eigen::VectorXd::Zero(1),
                              kPaperSigmaMin);
}

bool CartPoleAcceptableRegion::Contains(const Eigen::VectorXd& x) const {
  return std::abs(x(0)) <= max_abs_position && std::abs(x(2)) <= max_abs_angle;
}

}  // namespace natgrad
