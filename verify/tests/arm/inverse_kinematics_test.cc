// Inverse kinematics by Ceres on the MuJoCo arm: targets made by forward kinematics are hit,
// the ranges hold, an unreachable target is reported as such.
#include "natgrad/arm/inverse_kinematics.h"

#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/refusal.h"

namespace natgrad {
namespace inverse_kinematics_test {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::VectorXd RestPosture() {
  Eigen::VectorXd q(kArmJoints);
  q << 10, 10, 0, 20, 0, 0, 0;
  return q * kDeg;
}

TEST(InverseKinematics, HitsTargetsThatForwardKinematicsMade) {
  const HumanoidArm arm;
  ArmData data(arm);
  for (const Eigen::VectorXd& degrees :
       {Eigen::VectorXd((Eigen::VectorXd(kArmJoints) << 60, 30, 20, 90, 30, 20, 10).finished()),
        Eigen::VectorXd(
            (Eigen::VectorXd(kArmJoints) << 120, 80, -40, 40, -60, 50, -10).finished())}) {
    const Eigen::Vector3d target = arm.HandPosition(data, degrees * kDeg);
    const InverseKinematicsResult ik = SolveInverseKinematics(arm, data, target, RestPosture());
    EXPECT_TRUE(ik.reached) << ik.message;
    EXPECT_LT((arm.HandPosition(data, ik.q) - target).norm(), 1e-6);
    for (int j = 0; j < kArmJoints; ++j) {
      EXPECT_GE(ik.q(j), arm.lower()(j));
      EXPECT_LE(ik.q(j), arm.upper()(j));
    }
  }
}

TEST(InverseKinematics, ReportsAnUnreachableTarget) {
  // The hand site is at most 0.335 + 0.263 + 0.097 = 0.695 m from the shoulder.
  const HumanoidArm arm;
  ArmData data(arm);
  const InverseKinematicsResult ik =
      SolveInverseKinematics(arm, data, Eigen::Vector3d(1.5, 0.0, 0.0), RestPosture());
  EXPECT_FALSE(ik.reached);
  EXPECT_NEAR(ik.position_error, 1.5 - 0.695, 1e-3);
}

TEST(InverseKinematics, RejectsARestPostureOutsideTheRanges) {
  const HumanoidArm arm;
  ArmData data(arm);
  Eigen::VectorXd rest = RestPosture();
  rest(3) = -0.1;
  {
    const std::string refusal = testing::RefusalOf(
        [&] { SolveInverseKinematics(arm, data, Eigen::Vector3d(0.3, 0.0, -0.3), rest); });
    EXPECT_NE(refusal.find("joint EB of the rest posture = -0.1 rad"), std::string::npos)
        << refusal;
  }
  EXPECT_THROW(SolveInverseKinematics(arm, data, Eigen::Vector3d(NAN, 0.0, 0.0), RestPosture()),
               std::invalid_argument);
}

}  // namespace inverse_kinematics_test
}  // namespace natgrad
