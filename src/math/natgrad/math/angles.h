// Angles between vectors, Euclidean and in a metric, and radians to degrees.
#ifndef NATGRAD_MATH_ANGLES_H_
#define NATGRAD_MATH_ANGLES_H_

#include <numbers>

#include <Eigen/Core>

namespace natgrad {

// The angle between a and b in [0, π]; π/2 if either is zero.
double Angle(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
// The same in the metric M (symmetric positive semi-definite, e.g. a Fisher matrix, where a
// natural gradient is the steepest direction): acos(aᵀMb/(‖a‖_M‖b‖_M)); π/2 if a norm is 0.
double MetricAngle(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& M);

constexpr double Degrees(double radians) { return radians * (180.0 / std::numbers::pi); }

}  // namespace natgrad

#endif  // NATGRAD_MATH_ANGLES_H_
