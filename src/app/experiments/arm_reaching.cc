#include "app/experiments/arm_reaching.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "natgrad/arm/inverse_kinematics.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"

namespace natgrad::app {
namespace {

constexpr double kTau = 0.5, kDt = 0.005;
// Goals stay 5° inside every range: learned movements may overshoot them a little.
constexpr double kGoalMargin = 5.0 * std::numbers::pi / 180.0;
constexpr double kMaxTargetDistance = 1.6;  // m: twice the arm's length
constexpr int kSteps = 100;

MovementPrimitive ArmPrimitive() {
  const DmpConstants c;
  return MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), kTau, kDt, kSteps);
}

// All 7 joints: the moving ones from their weights, the others held at their start.
ArmTrajectory Movement(const ArmReachingResult& r, const std::vector<ReachingTask>& tasks,
                       const std::vector<Eigen::VectorXd>& weights) {
  ArmTrajectory t{kDt, Eigen::MatrixXd(kSteps + 1, kArmJoints),
                  Eigen::MatrixXd::Zero(kSteps + 1, kArmJoints),
                  Eigen::MatrixXd::Zero(kSteps + 1, kArmJoints)};
  for (int j = 0; j < kArmJoints; ++j) t.position.col(j).setConstant(r.start(j));
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const DmpTrajectory d =
        tasks[i].primitive().Rollout(tasks[i].start(), tasks[i].goal(), weights[i]);
    const int j = r.learned_joints[i];
    t.position.col(j) = d.position;
    t.velocity.col(j) = d.velocity;
    t.acceleration.col(j) = d.acceleration;
  }
  return t;
}

}  // namespace

Eigen::VectorXd ArmRestPosture() {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(kArmJoints);
  q(0) = q(1) = 10.0 * std::numbers::pi / 180.0;
  q(3) = 20.0 * std::numbers::pi / 180.0;
  return q;
}

void ArmReachingOptions::Validate() const {
  ValidateMember("learning", [&] { learning.Validate(method); });
  RequireOptionPositive("sigma_per_reach", sigma_per_reach);
  RequireOptionAtLeast("runs", runs, 1);
}

ArmReachingResult LearnArmReach(const HumanoidArm& arm, const Eigen::Vector3d& target,
                                const ArmReachingOptions& o) {
  o.Validate();
  ArmData data(arm);  // the scratch space of every arm computation below
  // The arm (upper arm, forearm and hand of a 1.80 m human, about 0.8 m) cannot move its hand
  // further than twice its length from the rest position: farther targets are refused before
  // the inverse kinematics is asked (it would work on infinite residuals).
  const std::string named = "target (" + FormatNumber(target(0)) + ", " + FormatNumber(target(1)) +
                            ", " + FormatNumber(target(2)) + ") m is ";
  const double distance = (target - arm.HandPosition(data, ArmRestPosture())).norm();
  if (!(distance <= kMaxTargetDistance)) {
    throw std::invalid_argument(named + FormatNumber(distance) +
                                " m from the hand's rest position; the arm reaches less than " +
                                FormatNumber(kMaxTargetDistance) + " m from it");
  }
  const InverseKinematicsResult ik =
      SolveInverseKinematics(arm, data, target, ArmRestPosture(), kGoalMargin);
  if (!ik.reached) {
    throw std::invalid_argument(named +
                                "out of the arm's reach: the closest hand position "
                                "inside the joint ranges is " +
                                FormatNumber(ik.position_error) + " m away");
  }
  ArmReachingResult r;
  r.target = target;
  r.start = ArmRestPosture();
  r.goal = ik.q;
  r.ik_error = ik.position_error;
  std::vector<ReachingTask> tasks;
  for (int j = 0; j < kArmJoints; ++j) {
    const double reach = r.goal(j) - r.start(j);
    if (std::abs(reach) < 1e-9) continue;
    r.learned_joints.push_back(j);
    tasks.emplace_back(ArmPrimitive(), r.start(j), r.goal(j),
                       ReachingCostWeights{.velocity_per_sample = o.velocity_per_sample},
                       ForcingExploration::kFeatureSpan, o.sigma_per_reach * std::abs(reach));
  }
  if (tasks.empty()) throw std::invalid_argument("the target is the rest posture's hand position");
  r.experiment = RunReachingExperiment(tasks, o.method, o.learning, o.seed, o.runs);
  std::vector<Eigen::VectorXd> zero;
  for (const ReachingTask& t : tasks)
    zero.push_back(Eigen::VectorXd::Zero(t.primitive().weight_count()));
  r.initial = Movement(r, tasks, zero);
  const ReachingRun& executed = r.experiment.runs.front();
  if (!executed.completed()) {
    throw std::invalid_argument("run 0: " + executed.message +
                                "; there is no movement to execute on the arm");
  }
  r.learned = Movement(r, tasks, executed.weights);
  r.initial_tracking = arm.Track(data, r.initial);
  r.learned_tracking = arm.Track(data, r.learned);
  return r;
}

}  // namespace natgrad::app
