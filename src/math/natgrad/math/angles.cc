#include "natgrad/math/angles.h"

#include <algorithm>
#include <cmath>

namespace natgrad {

double Angle(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double norms = a.norm() * b.norm();
  if (!(norms > 0.0)) return std::numbers::pi / 2.0;
  return std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0));
}

double MetricAngle(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& M) {
  const double norms = std::sqrt(a.dot(M * a) * b.dot(M * b));
  if (!(norms > 0.0)) return std::numbers::pi / 2.0;
  return std::acos(std::clamp(a.dot(M * b) / norms, -1.0, 1.0));
}

}  // namespace natgrad
