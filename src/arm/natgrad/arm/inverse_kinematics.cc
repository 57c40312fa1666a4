#include "natgrad/arm/inverse_kinematics.h"

#include <cmath>
#include <stdexcept>

#include <ceres/ceres.h>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr double kPostureWeight = 1e-2;

// p(q) − p*, with MuJoCo's exact Jacobian.
class HandResidual : public ceres::SizedCostFunction<3, kArmJoints> {
 public:
  HandResidual(const HumanoidArm& arm, ArmData& data, const Eigen::Vector3d& target)
      : arm_(arm), data_(data), target_(target) {}

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::VectorXd> q(parameters[0], kArmJoints);
    Eigen::Map<Eigen::Vector3d> r(residuals);
    r = arm_.HandPosition(data_, q) - target_;
    if (jacobians && jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, 3, kArmJoints, Eigen::RowMajor>> J(jacobians[0]);
      J = arm_.HandJacobian(data_, q);
    }
    return true;
  }

 private:
  const HumanoidArm& arm_;
  ArmData& data_;  // Evaluate is const for Ceres; the scratch space is the caller's
  Eigen::Vector3d target_;
};

// √λ(q − q_r).
struct PostureResidual {
  template <typename T>
  bool operator()(const T* q, T* residual) const {
    for (int j = 0; j < kArmJoints; ++j) residual[j] = sqrt_weight * (q[j] - rest[j]);
    return true;
  }
  Eigen::VectorXd rest;
  double sqrt_weight;
};

ceres::Solver::Summary Solve(const HumanoidArm& arm, ArmData& data, const Eigen::Vector3d& target,
                             const Eigen::VectorXd& rest, double margin, double posture_weight,
                             Eigen::VectorXd& q) {
  ceres::Problem problem;
  problem.AddResidualBlock(new HandResidual(arm, data, target), nullptr, q.data());
  if (posture_weight > 0.0) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PostureResidual, kArmJoints, kArmJoints>(
            new PostureResidual{rest, std::sqrt(posture_weight)}),
        nullptr, q.data());
  }
  for (int j = 0; j < kArmJoints; ++j) {
    problem.SetParameterLowerBound(q.data(), j, arm.lower()(j) + margin);
    problem.SetParameterUpperBound(q.data(), j, arm.upper()(j) - margin);
  }
  ceres::Solver::Options options;
  options.max_num_iterations = 200;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return summary;
}

}  // namespace

InverseKinematicsResult SolveInverseKinematics(const HumanoidArm& arm, ArmData& data,
                                               const Eigen::Vector3d& target,
                                               const Eigen::VectorXd& rest_posture, double margin,
                                               double tolerance) {
  RequireFinite("IK target", target);
  RequirePositive("IK tolerance", tolerance);
  const double narrowest = (arm.upper() - arm.lower()).minCoeff();
  RequireInClosedInterval("IK range margin", margin, 0.0, 0.25 * narrowest);
  arm.RequireInRange(rest_posture, " of the rest posture");
  for (int j = 0; j < kArmJoints; ++j) {
    if (rest_posture(j) < arm.lower()(j) + margin || rest_posture(j) > arm.upper()(j) - margin) {
      throw std::invalid_argument("joint " + HumanoidArm::JointNames()[j] +
                                  " of the rest posture = " + FormatNumber(rest_posture(j)) +
                                  " rad lies within the IK margin " + FormatNumber(margin) +
                                  " rad of its range");
    }
  }
  Eigen::VectorXd q = rest_posture;
  Solve(arm, data, target, rest_posture, margin, kPostureWeight, q);
  const ceres::Solver::Summary summary = Solve(arm, data, target, rest_posture, margin, 0.0, q);
  const double error = (arm.HandPosition(data, q) - target).norm();
  return {q, error, error <= tolerance, summary.BriefReport()};
}

}  // namespace natgrad
