// The paper's experiment 4.2 on the arm: a Cartesian target becomes joint goals g_k by inverse
// kinematics from the rest posture q_r = y_0 (goals kept 5° inside the ranges); each DOF gets a
// movement primitive (τ = 0.5 s, dt = 5 ms, 10 weights) and the reaching task (docs/dmp.md); eNAC
// or episodic REINFORCE learns all DOFs from w = 0 over R runs; run 0's learned movement is
// executed on the MuJoCo arm. A DOF whose goal equals its start (|g − y_0| < 1e-9 rad) has nothing
// to learn and holds.
#ifndef NATGRAD_APP_EXPERIMENTS_ARM_REACHING_H_
#define NATGRAD_APP_EXPERIMENTS_ARM_REACHING_H_

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "app/experiments/reaching_experiment.h"
#include "natgrad/arm/humanoid_arm.h"

namespace natgrad::app {

struct ArmReachingOptions {
  EpisodicMethod method = EpisodicMethod::kEnac;
  ReachingLearningOptions learning;  // its step: κ = 120 for eNAC; set α (30) for REINFORCE
  double sigma_per_reach = 3.0;      // exploration σ_k = this × |g_k − y_0,k|
  bool velocity_per_sample = true;   // the task's Δ (docs/dmp.md)
  std::uint64_t seed = 1;
  int runs = 1;

  // @throws std::invalid_argument naming the field: sigma_per_reach finite and > 0,
  //   runs ≥ 1, or as learning.Validate(method) ("learning.step: …").
  void Validate() const;
};

struct ArmReachingResult {
  Eigen::Vector3d target;
  Eigen::VectorXd start, goal;      // y_0 = q_r and the IK goals, rad
  double ik_error;                  // ‖p(g) − target‖, m
  std::vector<int> learned_joints;  // the DOFs that move, in joint order
  ReachingExperiment experiment;    // over the moving DOFs
  ArmTrajectory initial, learned;   // w = 0 and run 0's final weights, all 7 joints
  TrackingReport initial_tracking, learned_tracking;
};

// The arm's rest posture: SFE 10°, SAA 10°, EB 20°, the rest 0.
Eigen::VectorXd ArmRestPosture();

// @throws std::invalid_argument if IK cannot reach the target within 1e-6 m (the message gives
//   the remaining distance), as ArmReachingOptions::Validate, or if a movement leaves the
//   ranges.
ArmReachingResult LearnArmReach(const HumanoidArm& arm, const Eigen::Vector3d& target,
                                const ArmReachingOptions& options);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_ARM_REACHING_H_
