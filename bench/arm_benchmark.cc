// Speed of the humanoid arm's MuJoCo computations (docs/benchmarks.md records the figures):
// forward kinematics, the hand Jacobian, one inverse-kinematics solve (two Ceres stages, each
// evaluation a kinematics and Jacobian call) and computed-torque tracking of a 0.5 s reach.
#include <benchmark/benchmark.h>

#include "app/experiments/arm_reaching.h"
#include "natgrad/arm/humanoid_arm.h"
#include "natgrad/arm/inverse_kinematics.h"

namespace natgrad::app {
namespace {

void BM_HandPosition(benchmark::State& state) {
  const HumanoidArm arm;
  ArmData data(arm);
  const Eigen::VectorXd q = ArmRestPosture();
  for (auto _ : state) benchmark::DoNotOptimize(arm.HandPosition(data, q).x());
}
BENCHMARK(BM_HandPosition);

void BM_HandJacobian(benchmark::State& state) {
  const HumanoidArm arm;
  ArmData data(arm);
  const Eigen::VectorXd q = ArmRestPosture();
  for (auto _ : state) benchmark::DoNotOptimize(arm.HandJacobian(data, q)(0, 0));
}
BENCHMARK(BM_HandJacobian);

void BM_InverseKinematics(benchmark::State& state) {
  const HumanoidArm arm;
  ArmData data(arm);
  const Eigen::Vector3d target(0.4, -0.1, -0.2);  // the report's reaching target
  for (auto _ : state) {
    benchmark::DoNotOptimize(SolveInverseKinematics(arm, data, target, ArmRestPosture()).q(0));
  }
}
BENCHMARK(BM_InverseKinematics)->Unit(benchmark::kMicrosecond);

// A cosine reach of every joint by 0.2 rad from the rest posture in 0.5 s, sampled at 5 ms.
ArmTrajectory CosineReach() {
  constexpr int kSamples = 101;
  constexpr double kDt = 0.005, kAmplitude = 0.2, kPi = 3.14159265358979323846;
  ArmTrajectory t{kDt, Eigen::MatrixXd(kSamples, kArmJoints), Eigen::MatrixXd(kSamples, kArmJoints),
                  Eigen::MatrixXd(kSamples, kArmJoints)};
  const Eigen::VectorXd rest = ArmRestPosture();
  const double w = kPi / ((kSamples - 1) * kDt);
  for (int k = 0; k < kSamples; ++k) {
    const double s = w * k * kDt;
    for (int j = 0; j < kArmJoints; ++j) {
      t.position(k, j) = rest(j) + 0.5 * kAmplitude * (1.0 - std::cos(s));
      t.velocity(k, j) = 0.5 * kAmplitude * w * std::sin(s);
      t.acceleration(k, j) = 0.5 * kAmplitude * w * w * std::cos(s);
    }
  }
  return t;
}

void BM_TrackReach(benchmark::State& state) {
  const HumanoidArm arm;
  ArmData data(arm);
  const ArmTrajectory reach = CosineReach();
  for (auto _ : state) benchmark::DoNotOptimize(arm.Track(data, reach).max_abs_error);
}
BENCHMARK(BM_TrackReach)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace natgrad::app
