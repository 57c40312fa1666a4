#include "natgrad/arm/humanoid_arm.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "natgrad/math/angles.h"
#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace internal {
extern const char kHumanoidArmMjcf[];
}  // namespace internal
namespace {

constexpr double kTrackingOmega = 2.0 * std::numbers::pi * 10.0;  // ω of the error dynamics

mjModel* LoadBuiltInModel() {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "humanoid_arm.xml";
  const int size = static_cast<int>(std::strlen(internal::kHumanoidArmMjcf));
  if (mj_makeEmptyFileVFS(vfs.get(), name, size) != 0) {
    throw std::runtime_error("MuJoCo could not make room for the arm model in memory");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], internal::kHumanoidArmMjcf, size);
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo refused the arm model: ") + error);
  return m;
}

// The sample's value of joint j in degrees too, for messages.
std::string Angle(double rad) {
  return FormatNumber(rad) + " rad (" + FormatNumber(Degrees(rad)) + " deg)";
}

}  // namespace

void HumanoidArm::ModelDeleter::operator()(mjModel_* m) const { mj_deleteModel(m); }
void ArmData::DataDeleter::operator()(mjData_* d) const { mj_deleteData(d); }

ArmData::ArmData(const HumanoidArm& arm)
    : model_(arm.model_.get()), data_(mj_makeData(arm.model_.get())) {
  if (!data_) throw std::runtime_error("MuJoCo could not allocate the arm's data");
}
ArmData::~ArmData() = default;
ArmData::ArmData(ArmData&&) noexcept = default;
ArmData& ArmData::operator=(ArmData&&) noexcept = default;

mjData* HumanoidArm::Scratch(ArmData& data) const {
  if (data.model_ != model_.get()) {
    throw std::invalid_argument("the ArmData was made from another HumanoidArm");
  }
  return data.data_.get();
}

mjData* HumanoidArm::Posed(ArmData& data, const Eigen::VectorXd& q) const {
  mjData* d = Scratch(data);
  RequireShape("joint angles", q, kArmJoints, 1);
  RequireFinite("joint angles", q);
  for (int j = 0; j < kArmJoints; ++j) d->qpos[j] = q(j);
  return d;
}

const std::array<std::string, kArmJoints>& HumanoidArm::JointNames() {
  static const std::array<std::string, kArmJoints> names{"SFE", "SAA", "HR", "EB",
                                                         "WR",  "WFE", "WAA"};
  return names;
}

HumanoidArm::HumanoidArm() : model_(LoadBuiltInModel()) {
  const mjModel* m = model_.get();
  if (m->nq != kArmJoints || m->nv != kArmJoints || m->nu != kArmJoints) {
    throw std::runtime_error("the arm model must have 7 joints and 7 motors");
  }
  lower_.resize(kArmJoints);
  upper_.resize(kArmJoints);
  torque_limits_.resize(kArmJoints);
  for (int j = 0; j < kArmJoints; ++j) {
    const int id = mj_name2id(m, mjOBJ_JOINT, JointNames()[j].c_str());
    const int motor = mj_name2id(m, mjOBJ_ACTUATOR, JointNames()[j].c_str());
    if (id != j || motor != j || m->actuator_trnid[2 * motor] != id) {
      throw std::runtime_error("the arm model must list joint and motor " + JointNames()[j] +
                               " in position " + std::to_string(j));
    }
    lower_(j) = m->jnt_range[2 * j];
    upper_(j) = m->jnt_range[2 * j + 1];
    torque_limits_(j) = m->actuator_ctrlrange[2 * j + 1];
  }
}

HumanoidArm::~HumanoidArm() = default;

double HumanoidArm::timestep() const { return model_->opt.timestep; }

double HumanoidArm::total_mass() const {
  double mass = 0.0;
  for (int b = 0; b < model_->nbody; ++b) mass += model_->body_mass[b];
  return mass;
}

void HumanoidArm::RequireInRange(const Eigen::VectorXd& q, const std::string& where) const {
  RequireShape("joint angles" + where, q, kArmJoints, 1);
  RequireFinite("joint angles" + where, q);
  for (int j = 0; j < kArmJoints; ++j) {
    if (q(j) < lower_(j) || q(j) > upper_(j)) {
      throw std::invalid_argument("joint " + JointNames()[j] + where + " = " + Angle(q(j)) +
                                  " leaves its range [" + Angle(lower_(j)) + ", " +
                                  Angle(upper_(j)) + "]");
    }
  }
}

// Forward kinematics reads qpos alone (the model has no mocap bodies).
Eigen::Vector3d HumanoidArm::HandPosition(ArmData& data, const Eigen::VectorXd& q) const {
  mjData* d = Posed(data, q);
  mj_kinematics(model_.get(), d);
  const int site = mj_name2id(model_.get(), mjOBJ_SITE, "hand");
  return Eigen::Vector3d(d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                         d->site_xpos[3 * site + 2]);
}

Eigen::Matrix<double, 3, kArmJoints> HumanoidArm::HandJacobian(ArmData& data,
                                                               const Eigen::VectorXd& q) const {
  mjData* d = Posed(data, q);
  mj_kinematics(model_.get(), d);
  mj_comPos(model_.get(), d);
  Eigen::Matrix<double, 3, kArmJoints, Eigen::RowMajor> J;
  mj_jacSite(model_.get(), d, J.data(), nullptr, mj_name2id(model_.get(), mjOBJ_SITE, "hand"));
  return J;
}

Eigen::VectorXd HumanoidArm::GravityTorque(ArmData& data, const Eigen::VectorXd& q) const {
  mjData* d = Posed(data, q);
  mju_zero(d->qvel, model_->nv);
  mj_forward(model_.get(), d);  // q̇ = 0: the bias force is gravity alone
  return Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, kArmJoints);
}

TrackingReport HumanoidArm::Track(ArmData& data, const ArmTrajectory& desired) const {
  const Eigen::Index samples = desired.position.rows();
  if (samples < 2 || desired.position.cols() != kArmJoints || desired.velocity.rows() != samples ||
      desired.velocity.cols() != kArmJoints || desired.acceleration.rows() != samples ||
      desired.acceleration.cols() != kArmJoints) {
    throw std::invalid_argument(
        "a desired arm trajectory needs >= 2 samples of 7 joints in "
        "position, velocity and acceleration, got " +
        std::to_string(samples) + "x" + std::to_string(desired.position.cols()));
  }
  RequireFinite("desired velocities", desired.velocity);
  RequireFinite("desired accelerations", desired.acceleration);
  for (Eigen::Index k = 0; k < samples; ++k) {
    RequireInRange(desired.position.row(k).transpose(), " at sample " + std::to_string(k));
  }
  const double h = timestep();
  const double ratio = desired.dt / h;
  const int substeps = static_cast<int>(std::lround(ratio));
  if (!(substeps >= 1 && std::abs(ratio - substeps) < 1e-9 * ratio)) {
    throw std::invalid_argument("trajectory step dt = " + FormatNumber(desired.dt) +
                                " s must be a positive multiple of the model's step " +
                                FormatNumber(h) + " s");
  }
  const mjModel* m = model_.get();
  mjData* d = Scratch(data);
  mj_resetData(m, d);  // a fresh simulation: time 0, no controls, no warm start
  for (int j = 0; j < kArmJoints; ++j) {
    d->qpos[j] = desired.position(0, j);
    d->qvel[j] = desired.velocity(0, j);
  }
  const int site = mj_name2id(m, mjOBJ_SITE, "hand");
  TrackingReport report{Eigen::MatrixXd(samples, kArmJoints),
                        Eigen::MatrixXd(samples, 3),
                        0.0,
                        0.0,
                        Eigen::VectorXd::Zero(kArmJoints),
                        0};
  double squared_error = 0.0;
  const auto record = [&](Eigen::Index k) {
    mj_kinematics(m, d);
    for (int j = 0; j < kArmJoints; ++j) {
      report.executed(k, j) = d->qpos[j];
      const double e = d->qpos[j] - desired.position(k, j);
      report.max_abs_error = std::max(report.max_abs_error, std::abs(e));
      squared_error += e * e;
    }
    for (int i = 0; i < 3; ++i) report.hand_path(k, i) = d->site_xpos[3 * site + i];
  };
  record(0);
  const double Kp = kTrackingOmega * kTrackingOmega, Kd = 2.0 * kTrackingOmega;
  Eigen::VectorXd a(kArmJoints), u(kArmJoints);
  for (Eigen::Index k = 0; k + 1 < samples; ++k) {
    for (int s = 0; s < substeps; ++s) {
      // Cubic Hermite on [t_k, t_{k+1}] at r = s/substeps: q_d, q̇_d; q̈_d linear.
      const double r = static_cast<double>(s) / substeps, T = desired.dt;
      const double h00 = 2 * r * r * r - 3 * r * r + 1, h10 = r * r * r - 2 * r * r + r,
                   h01 = -2 * r * r * r + 3 * r * r, h11 = r * r * r - r * r;
      const double d00 = (6 * r * r - 6 * r) / T, d10 = 3 * r * r - 4 * r + 1,
                   d01 = (-6 * r * r + 6 * r) / T, d11 = 3 * r * r - 2 * r;
      mj_step1(m, d);
      for (int j = 0; j < kArmJoints; ++j) {
        const double q0 = desired.position(k, j), q1 = desired.position(k + 1, j);
        const double v0 = desired.velocity(k, j), v1 = desired.velocity(k + 1, j);
        const double qd = h00 * q0 + h10 * T * v0 + h01 * q1 + h11 * T * v1;
        const double vd = d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1;
        const double ad = (1 - r) * desired.acceleration(k, j) + r * desired.acceleration(k + 1, j);
        a(j) = ad + Kp * (qd - d->qpos[j]) + Kd * (vd - d->qvel[j]);
      }
      mj_mulM(m, d, u.data(), a.data());
      bool saturated = false;
      for (int j = 0; j < kArmJoints; ++j) {
        const double torque = u(j) + d->qfrc_bias[j] - d->qfrc_passive[j];
        const double clamped = std::clamp(torque, -torque_limits_(j), torque_limits_(j));
        saturated = saturated || clamped != torque;
        report.max_abs_torque(j) = std::max(report.max_abs_torque(j), std::abs(clamped));
        d->ctrl[j] = clamped;
      }
      report.saturated_steps += saturated ? 1 : 0;
      mj_step2(m, d);
    }
    record(k + 1);
  }
  report.rms_error = std::sqrt(squared_error / (samples * kArmJoints));
  return report;
}

}  // namespace natgrad
