// Experiment 4.2 on the MuJoCo arm: IK goals, learning, and execution of the learned movement.
#include "app/experiments/arm_reaching.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad::app {
namespace arm_reaching_test {

const Eigen::Vector3d kTarget(0.4, -0.1, -0.2);

TEST(ArmReaching, EnacLearnsAMovementTheArmTracksInsideItsRanges) {
  const HumanoidArm arm;
  ArmData data(arm);
  ArmReachingOptions options;
  options.runs = 5;
  const ArmReachingResult r = LearnArmReach(arm, kTarget, options);
  EXPECT_LT(r.ik_error, 1e-6);
  EXPECT_EQ(r.learned_joints.size(), 7u);
  ASSERT_TRUE(r.experiment.median_trials_to_low_cost.has_value());
  EXPECT_LT(*r.experiment.median_trials_to_low_cost, 100);  // measured 60
  // Track refuses samples outside the ranges, so reaching here means they all are inside.
  EXPECT_LT(r.learned_tracking.max_abs_error, 3e-3);  // measured 1.21 mrad
  EXPECT_EQ(r.learned_tracking.saturated_steps, 0);
  // The paper's per-sample velocity sum makes the optimum stop short (docs/dmp.md): the hand
  // ends measurably short of the target while the zero-weight movement reaches it.
  const Eigen::Index last = r.learned.position.rows() - 1;
  EXPECT_GT((arm.HandPosition(data, r.learned.position.row(last).transpose()) - kTarget).norm(),
            0.05);
  EXPECT_LT((arm.HandPosition(data, r.initial.position.row(last).transpose()) - kTarget).norm(),
            1e-3);
}

TEST(ArmReaching, WithTheTimeIntegralCostTheLearnedReachArrives) {
  const HumanoidArm arm;
  ArmData data(arm);
  const ArmReachingResult r = LearnArmReach(
      arm, kTarget,
      {.learning = {.trials = 2000, .step = 700.0}, .velocity_per_sample = false, .runs = 1});
  const Eigen::Index last = r.learned.position.rows() - 1;
  EXPECT_LT((arm.HandPosition(data, r.learned.position.row(last).transpose()) - kTarget).norm(),
            0.01);
  EXPECT_LT(r.learned_tracking.max_abs_error, 5e-3);  // measured 2.55 mrad
}

TEST(ArmReaching, RefusesATargetOutOfReach) {
  const HumanoidArm arm;
  EXPECT_THROW(LearnArmReach(arm, Eigen::Vector3d(0.0, 0.0, -1.0), {}), std::invalid_argument);
}

}  // namespace arm_reaching_test
}  // namespace natgrad::app
