// The MuJoCo arm against independent routes: a hand-written kinematic chain, the static
// holding torque of point masses on the model's capsules, and tracking a minimum-jerk reach.
#include "natgrad/arm/humanoid_arm.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/dmp/dmp_fit.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace humanoid_arm_test {

constexpr double kDeg = std::numbers::pi / 180.0;
// Winter (2009) segments of the model file: lengths (m) and masses (kg).
constexpr double kUpperArm = 0.335, kForearm = 0.263, kHandSite = 0.097, kHand = 0.194;
constexpr double kUpperArmMass = 2.10, kForearmMass = 1.20, kHandMass = 0.45;

Eigen::VectorXd Posture(double sfe, double eb) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kArmJoints);
  q(0) = sfe;
  q(3) = eb;
  return q;
}

TEST(HumanoidArm, HasTheDocumentedJointsRangesAndMasses) {
  const HumanoidArm arm;
  EXPECT_EQ(HumanoidArm::JointNames()[0], "SFE");
  EXPECT_EQ(HumanoidArm::JointNames()[6], "WAA");
  EXPECT_NEAR(arm.lower()(0), -60 * kDeg, 1e-12);  // shoulder extension 60°
  EXPECT_NEAR(arm.upper()(0), 180 * kDeg, 1e-12);  // shoulder flexion 180°
  EXPECT_NEAR(arm.upper()(3), 150 * kDeg, 1e-12);  // elbow flexion 150°
  EXPECT_NEAR(arm.total_mass(), kUpperArmMass + kForearmMass + kHandMass, 1e-12);
  EXPECT_EQ(arm.torque_limits()(3), 60.0);
  EXPECT_EQ(arm.timestep(), 0.001);
}

TEST(HumanoidArm, HandPositionMatchesAPlanarChainInTheSagittalPlane) {
  // With only SFE and EB moving, the hand moves in the x-z plane: a two-link chain.
  const HumanoidArm arm;
  ArmData data(arm);
  for (const auto& [sfe, eb] :
       {std::pair{0.0, 0.0}, {90 * kDeg, 0.0}, {30 * kDeg, 60 * kDeg}, {-40 * kDeg, 120 * kDeg}}) {
    const double a = sfe, b = sfe + eb, l2 = kForearm + kHandSite;
    const Eigen::Vector3d chain(kUpperArm * std::sin(a) + l2 * std::sin(b), 0.0,
                                -kUpperArm * std::cos(a) - l2 * std::cos(b));
    EXPECT_MATRICES_NEAR(arm.HandPosition(data, Posture(sfe, eb)), chain, 1e-12);
  }
}

TEST(HumanoidArm, JacobianMatchesCentralDifferences) {
  const HumanoidArm arm;
  ArmData data(arm);
  Eigen::VectorXd q(kArmJoints);
  q << 0.4, 0.3, -0.2, 1.0, 0.3, 0.2, 0.1;
  Eigen::Matrix<double, 3, kArmJoints> fd;
  const double h = 1e-6;
  for (int j = 0; j < kArmJoints; ++j) {
    const Eigen::VectorXd e = h * Eigen::VectorXd::Unit(kArmJoints, j);
    fd.col(j) = (arm.HandPosition(data, q + e) - arm.HandPosition(data, q - e)) / (2 * h);
  }
  EXPECT_MATRICES_NEAR(arm.HandJacobian(data, q), fd, 1e-8);  // O(h²) plus round-off/h
}

TEST(HumanoidArm, HoldingTorqueAtTheShoulderIsTheMomentOfTheSegmentsWeights) {
  // Arm straight forward (SFE = 90°): capsules of uniform density put each segment's centre of
  // mass at its middle; the SFE torque is g Σ m_i x_i, the elbow's g Σ_{beyond} m_i (x_i − l_1).
  const HumanoidArm arm;
  ArmData data(arm);
  const double g = 9.81;
  const double x_forearm = kUpperArm + kForearm / 2, x_hand = kUpperArm + kForearm + kHand / 2;
  const double shoulder =
      g * (kUpperArmMass * kUpperArm / 2 + kForearmMass * x_forearm + kHandMass * x_hand);
  const double elbow = g * (kForearmMass * kForearm / 2 + kHandMass * (kForearm + kHand / 2));
  const Eigen::VectorXd torque = arm.GravityTorque(data, Posture(90 * kDeg, 0.0));
  // The bias force opposes the motion a torque must prevent: SFE's axis is −y, so gravity
  // pulls the arm towards −SFE and the holding torque is +: qfrc_bias = +moment.
  EXPECT_NEAR(torque(0), shoulder, 1e-9 * shoulder);
  EXPECT_NEAR(torque(3), elbow, 1e-9 * elbow);
  EXPECT_NEAR(arm.GravityTorque(data, Posture(0.0, 0.0)).norm(), 0.0, 1e-12);  // hanging
}

ArmTrajectory MinimumJerkReach(const Eigen::VectorXd& from, const Eigen::VectorXd& to) {
  const DmpConstants c;
  const MovementPrimitive p(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100);
  ArmTrajectory t{0.005, Eigen::MatrixXd(101, kArmJoints), Eigen::MatrixXd(101, kArmJoints),
                  Eigen::MatrixXd(101, kArmJoints)};
  for (int j = 0; j < kArmJoints; ++j) {
    const DmpTrajectory joint = MinimumJerkTemplate(p, from(j), to(j));
    t.position.col(j) = joint.position;
    t.velocity.col(j) = joint.velocity;
    t.acceleration.col(j) = joint.acceleration;
  }
  return t;
}

TEST(HumanoidArm, TracksAMinimumJerkReachWithinAMilliradian) {
  const HumanoidArm arm;
  ArmData data(arm);
  Eigen::VectorXd from(kArmJoints), to(kArmJoints);
  from << 10, 10, 0, 20, 0, 0, 0;
  to << 60, 30, 20, 90, 30, 20, 10;
  const TrackingReport report = arm.Track(data, MinimumJerkReach(from * kDeg, to * kDeg));
  EXPECT_LT(report.max_abs_error, 1e-3);  // measured in docs/dmp.md
  EXPECT_EQ(report.saturated_steps, 0);
  EXPECT_MATRICES_NEAR(report.hand_path.row(100).transpose(),
                       arm.HandPosition(data, report.executed.row(100).transpose()), 1e-12);
  for (int j = 0; j < kArmJoints; ++j) EXPECT_LE(report.max_abs_torque(j), arm.torque_limits()(j));
}

TEST(HumanoidArm, FittedPrimitivesReproduceAMinimumJerkReachOnTheArm) {
  // Imitation then execution: each joint's minimum-jerk template fitted by Ceres, the fitted
  // primitives rolled out and tracked. The executed joints stay within 0.8 % of each joint's
  // reach plus 1 mrad of the template (measured: 0.66 % at every joint, the fit's own largest
  // deviation being 0.68 %; its rms is 0.20 %, dmp_fit_test).
  const HumanoidArm arm;
  ArmData data(arm);
  Eigen::VectorXd from(kArmJoints), to(kArmJoints);
  from << 10, 10, 0, 20, 0, 0, 0;
  to << 60, 30, 20, 90, 30, 20, 10;
  from *= kDeg;
  to *= kDeg;
  const ArmTrajectory demo = MinimumJerkReach(from, to);
  const DmpConstants c;
  const MovementPrimitive p(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100);
  ArmTrajectory fitted = demo;
  for (int j = 0; j < kArmJoints; ++j) {
    const DmpTrajectory joint = {demo.dt, demo.position.col(j), demo.velocity.col(j),
                                 demo.acceleration.col(j)};
    const DmpTrajectory rollout = p.Rollout(from(j), to(j), FitWithCeres(p, joint, to(j)).weights);
    fitted.position.col(j) = rollout.position;
    fitted.velocity.col(j) = rollout.velocity;
    fitted.acceleration.col(j) = rollout.acceleration;
  }
  const TrackingReport report = arm.Track(data, fitted);
  for (int j = 0; j < kArmJoints; ++j) {
    const double bound = 8e-3 * std::abs(to(j) - from(j)) + 1e-3;
    EXPECT_LT((report.executed.col(j) - demo.position.col(j)).cwiseAbs().maxCoeff(), bound)
        << HumanoidArm::JointNames()[j];
  }
  EXPECT_EQ(report.saturated_steps, 0);
}

TEST(HumanoidArm, RefusesATrajectoryOutsideTheJointRanges) {
  const HumanoidArm arm;
  ArmData data(arm);
  Eigen::VectorXd from = Eigen::VectorXd::Zero(kArmJoints), to = from;
  from(3) = 10 * kDeg;
  to(3) = 170 * kDeg;  // elbow beyond 150°
  {
    const std::string refusal =
        testing::RefusalOf([&] { arm.Track(data, MinimumJerkReach(from, to)); });
    EXPECT_NE(refusal.find("joint EB at sample "), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("leaves its range [0 rad (0 deg), 2.61799 rad (150 deg)]"),
              std::string::npos)
        << refusal;
  }
  ArmTrajectory bad = MinimumJerkReach(from, from);
  bad.dt = 0.0025;
  EXPECT_THROW(arm.Track(data, bad), std::invalid_argument);  // not a multiple of 1 ms
  EXPECT_THROW(arm.HandPosition(data, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(HumanoidArm, ReusedDataGivesWhatFreshDataGivesBitForBit) {
  // A tracked reach leaves velocities, controls, time and warm starts in the data: the next
  // calls must not see them (the gravity torque would include the Coriolis terms of the last
  // velocity, which this test catches; a second track must not depend on the first's time,
  // controls or warm starts).
  const HumanoidArm arm;
  Eigen::VectorXd from(kArmJoints), to(kArmJoints);
  from << 10, 10, 0, 20, 0, 0, 0;
  to << 60, 30, 20, 90, 30, 20, 10;
  const ArmTrajectory reach = MinimumJerkReach(from * kDeg, to * kDeg);
  const Eigen::VectorXd q = to * kDeg;
  ArmData fresh_track(arm), fresh_gravity(arm), fresh_hand(arm), reused(arm);
  const TrackingReport first = arm.Track(reused, reach);
  EXPECT_EQ(arm.GravityTorque(reused, q), arm.GravityTorque(fresh_gravity, q));
  EXPECT_EQ(arm.HandPosition(reused, q), arm.HandPosition(fresh_hand, q));
  const TrackingReport second = arm.Track(reused, reach);
  const TrackingReport fresh = arm.Track(fresh_track, reach);
  EXPECT_EQ(second.executed, fresh.executed);
  EXPECT_EQ(second.executed, first.executed);
  EXPECT_EQ(second.max_abs_torque, fresh.max_abs_torque);
}

TEST(HumanoidArm, RefusesTheDataOfAnotherArm) {
  const HumanoidArm arm, other;
  ArmData data(other);
  EXPECT_EQ(testing::RefusalOf([&] { arm.HandPosition(data, Eigen::VectorXd::Zero(kArmJoints)); }),
            "the ArmData was made from another HumanoidArm");
}

}  // namespace humanoid_arm_test
}  // namespace natgrad
