// Inverse kinematics of the arm's hand for a Cartesian target, with Ceres: the joint ranges,
// narrowed by a margin on each side, are bounds (so that a movement that overshoots its goal
// a little stays inside the ranges), and the 4 redundant DOFs are resolved towards a rest
// posture q_r in two stages,
//
//   1. min ‖p(q) − p*‖² + λ‖q − q_r‖²  (λ = 1e-2 m²/rad², from q_r),
//   2. min ‖p(q) − p*‖²                 (from stage 1's q: the nearest exact solution),
//
// with p(q) the hand position and its Jacobian from MuJoCo (HumanoidArm::HandJacobian), every
// evaluation on the caller's ArmData (Ceres evaluates on the calling thread).
#ifndef NATGRAD_ARM_INVERSE_KINEMATICS_H_
#define NATGRAD_ARM_INVERSE_KINEMATICS_H_

#include <string>

#include <Eigen/Core>

#include "natgrad/arm/humanoid_arm.h"

namespace natgrad {

struct InverseKinematicsResult {
  Eigen::VectorXd q;      // the joint angles found, within the ranges
  double position_error;  // ‖p(q) − p*‖, m
  bool reached;           // position_error ≤ tolerance
  std::string message;    // Ceres' report of stage 2
};

// @throws std::invalid_argument if the target is not finite, q_r is outside the narrowed
//   ranges, the tolerance is not > 0, or the margin is negative or closes a range.
InverseKinematicsResult SolveInverseKinematics(const HumanoidArm& arm, ArmData& data,
                                               const Eigen::Vector3d& target,
                                               const Eigen::VectorXd& rest_posture,
                                               double margin = 0.0, double tolerance = 1e-6);

}  // namespace natgrad

#endif  // NATGRAD_ARM_INVERSE_KINEMATICS_H_
