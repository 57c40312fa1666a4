// The 7-DOF humanoid arm of the paper's experiment 4.2, simulated by MuJoCo. The model
// (humanoid_arm.xml, compiled into the library; it cites its anthropometric sources) has the
// joints of the robot DB in the SL convention: shoulder SFE, SAA, HR, elbow EB, wrist WR,
// WFE, WAA, each driven by a torque motor with limits.
//
// Track executes a desired joint trajectory (q_d, q̇_d, q̈_d) by computed-torque control at the
// model's 1 ms step, between the samples a cubic Hermite interpolation of (q_d, q̇_d):
//
//   u = M(q)(q̈_d + K_p(q_d − q) + K_d(q̇_d − q̇)) + c(q, q̇) − f_passive(q̇),  clamped to the limits,
//
// with M, c (Coriolis, centrifugal, gravity) and the passive joint damping from MuJoCo, and
// K_p = ω², K_d = 2ω (critically damped error dynamics, ω = 2π·10 Hz).
//
// Model and data apart, as in Pinocchio: HumanoidArm is the immutable model (MuJoCo's
// mjModel), shared by every thread; ArmData is the scratch space of one thread (mjData), made
// once by its caller and passed to every computation, so that no call allocates (before this
// split each call made its own mjData: 130 µs of a 1 µs kinematics call, docs/benchmarks.md).
// What a call leaves in the data means nothing to the next: each sets the state it reads.
#ifndef NATGRAD_ARM_HUMANOID_ARM_H_
#define NATGRAD_ARM_HUMANOID_ARM_H_

#include <array>
#include <memory>
#include <string>

#include <Eigen/Core>

struct mjModel_;
struct mjData_;

namespace natgrad {

inline constexpr int kArmJoints = 7;

// Samples k = 0 … K of the desired joint trajectory, one column per joint, dt apart.
struct ArmTrajectory {
  double dt;
  Eigen::MatrixXd position, velocity, acceleration;
};

struct TrackingReport {
  Eigen::MatrixXd executed;        // q at the samples (rows) per joint (columns)
  Eigen::MatrixXd hand_path;       // the hand site's position at the samples, m
  double max_abs_error;            // max over samples and joints of |q − q_d|, rad
  double rms_error;                // over samples and joints, rad
  Eigen::VectorXd max_abs_torque;  // per joint, N·m
  int saturated_steps;             // simulation steps where some motor was at its limit
};

class HumanoidArm;

// One thread's scratch space for the computations of the arm it was made from.
class ArmData {
 public:
  explicit ArmData(const HumanoidArm& arm);
  ~ArmData();
  ArmData(ArmData&&) noexcept;
  ArmData& operator=(ArmData&&) noexcept;

 private:
  friend class HumanoidArm;
  struct DataDeleter {
    void operator()(mjData_* d) const;
  };
  const mjModel_* model_;  // the arm's model, to refuse data of another arm
  std::unique_ptr<mjData_, DataDeleter> data_;
};

class HumanoidArm {
 public:
  // Loads the built-in model. @throws std::runtime_error with MuJoCo's message if it fails.
  HumanoidArm();
  ~HumanoidArm();
  HumanoidArm(const HumanoidArm&) = delete;
  HumanoidArm& operator=(const HumanoidArm&) = delete;

  static const std::array<std::string, kArmJoints>& JointNames();
  // Joint ranges [lower, upper] in rad, and the motors' torque limits in N·m.
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& torque_limits() const { return torque_limits_; }
  double timestep() const;
  double total_mass() const;

  // Every computation takes the caller's ArmData, made from this arm.
  // @throws std::invalid_argument if `data` was made from another HumanoidArm.

  // The hand site's position (m) at joint angles q, and its 3 × 7 positional Jacobian.
  // @throws std::invalid_argument if q has not 7 finite entries.
  Eigen::Vector3d HandPosition(ArmData& data, const Eigen::VectorXd& q) const;
  Eigen::Matrix<double, 3, kArmJoints> HandJacobian(ArmData& data, const Eigen::VectorXd& q) const;
  // The torques that hold the arm still at q against gravity.
  Eigen::VectorXd GravityTorque(ArmData& data, const Eigen::VectorXd& q) const;

  // @throws std::invalid_argument naming the joint, sample and value if the trajectory leaves
  //   a joint range, is not finite, has not 7 columns and ≥ 2 equal-length rows, or its dt is
  //   not a positive multiple of the model's step.
  TrackingReport Track(ArmData& data, const ArmTrajectory& desired) const;

  // Throws unless every q is inside the ranges (the check Track applies to each sample).
  void RequireInRange(const Eigen::VectorXd& q, const std::string& where) const;

 private:
  friend class ArmData;
  struct ModelDeleter {
    void operator()(mjModel_* m) const;
  };
  // data's mjData, and the same with q in qpos. @throws std::invalid_argument as above.
  mjData_* Scratch(ArmData& data) const;
  mjData_* Posed(ArmData& data, const Eigen::VectorXd& q) const;
  std::unique_ptr<mjModel_, ModelDeleter> model_;
  Eigen::VectorXd lower_, upper_, torque_limits_;
};

}  // namespace natgrad

#endif  // NATGRAD_ARM_HUMANOID_ARM_H_
