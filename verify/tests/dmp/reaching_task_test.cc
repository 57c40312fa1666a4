// The reaching task of section 4.2 against its open-loop LQ reference: the movement primitive's
// rollout and the stacked matrices of OpenLoopLqReference are two routes to the same cost, and
// Richardson differences of the rollout's cost check the closed-form gradient.
#include "natgrad/dmp/reaching_task.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace reaching_task_test {

// The two routes sum 100 squares of O(1–10) numbers differently: 1e-10 relative covers it.
constexpr double kRouteTolerance = 1e-10;
// Richardson differences of a quadratic are exact up to round-off of J ~ 10³ at steps ~ 1:
// measured error ≤ 1e-7 relative.
constexpr double kDifferenceTolerance = 1e-6;

ReachingTask Task(ForcingExploration exploration, ReachingCostWeights weights = {},
                  DmpIntegrator integrator = DmpIntegrator::kSemiImplicitEuler) {
  const DmpConstants c;
  return ReachingTask(
      MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100, integrator),
      0.2, 1.1, weights, exploration, 3.0);
}

constexpr DmpIntegrator kIntegrators[] = {DmpIntegrator::kSemiImplicitEuler,
                                          DmpIntegrator::kExactHold};

Eigen::VectorXd SomeWeights() {
  Eigen::VectorXd w(10);
  w << -100, -300, -700, -1500, -3000, -6000, -9000, -7000, -2500, 1e5;
  return w;
}

TEST(ReachingTask, NoiseFreeCostEqualsTheReferenceWithoutExploration) {
  for (ForcingExploration e : {ForcingExploration::kPerStep, ForcingExploration::kFeatureSpan}) {
    for (bool per_sample : {true, false}) {
      for (DmpIntegrator integrator : kIntegrators) {
        SCOPED_TRACE(static_cast<int>(integrator));
        const ReachingTask task = Task(e, {.velocity_per_sample = per_sample}, integrator);
        const reference::OpenLoopLqReference ref(task.LqProblem());
        for (const Eigen::VectorXd& w :
             {Eigen::VectorXd(Eigen::VectorXd::Zero(10)), SomeWeights()}) {
          EXPECT_NEAR(task.Cost(w), ref.J(w) - ref.ExplorationCost(), kRouteTolerance * ref.J(w));
        }
      }
    }
  }
}

// The reference's mean states s_{1:N} against the rollout's positions and velocities.
void ReferenceMeanStatesAreTheRollout(const ReachingTask& task) {
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const DmpTrajectory tr = task.primitive().Rollout(task.start(), task.goal(), SomeWeights());
  const Eigen::MatrixXd states = ref.MeanStates(SomeWeights());
  EXPECT_MATRICES_NEAR(states.col(0), (tr.position.tail(100).array() - task.goal()).matrix(),
                       kRouteTolerance);
  EXPECT_MATRICES_NEAR(states.col(1) / task.primitive().tau(), tr.velocity.tail(100),
                       kRouteTolerance);
}

TEST(ReachingTask, ReferenceMeanStatesAreTheRollout) {
  for (DmpIntegrator integrator : kIntegrators) {
    SCOPED_TRACE(static_cast<int>(integrator));
    ReferenceMeanStatesAreTheRollout(Task(ForcingExploration::kPerStep, {}, integrator));
  }
}

TEST(ReachingTask, ClosedFormGradientMatchesRichardsonDifferencesOfTheRollout) {
  for (DmpIntegrator integrator : kIntegrators) {
    SCOPED_TRACE(static_cast<int>(integrator));
    const ReachingTask task = Task(ForcingExploration::kFeatureSpan, {}, integrator);
    const reference::OpenLoopLqReference ref(task.LqProblem());
    const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
        [&](const Eigen::VectorXd& w) { return task.Cost(w); }, SomeWeights());
    EXPECT_MATRICES_NEAR(ref.Gradient(SomeWeights()), fd.gradient, kDifferenceTolerance);
  }
}

TEST(ReachingTask, MinimiserZeroesTheGradientAndBeatsItsNeighbours) {
  const ReachingTask task = Task(ForcingExploration::kFeatureSpan);
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w_star = ref.Minimiser();
  const double J_star = ref.J(w_star);
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd step =
        1e-3 * std::max(1.0, std::abs(w_star(i))) * Eigen::VectorXd::Unit(10, i);
    EXPECT_GT(ref.J(w_star + step), J_star);
    EXPECT_GT(ref.J(w_star - step), J_star);
  }
  // The gradient at w* vanishes relative to the gradient at w = 0.
  EXPECT_LT(ref.Gradient(w_star).norm(), 1e-8 * ref.Gradient(Eigen::VectorXd::Zero(10)).norm());
}

TEST(ReachingTask, BothExplorationsHaveTheFisherOfTheForcingTerm) {
  // F = ΦᵀΦ/σ² for white forcing noise and for its projection on the features' span.
  const ReachingTask per_step = Task(ForcingExploration::kPerStep);
  const ReachingTask span = Task(ForcingExploration::kFeatureSpan);
  const reference::OpenLoopLqProblem p = per_step.LqProblem();
  const Eigen::MatrixXd expected = p.Phi.transpose() * p.Phi / 9.0;
  EXPECT_MATRICES_NEAR(reference::OpenLoopLqReference(p).Fisher(), expected, 1e-9);
  EXPECT_MATRICES_NEAR(reference::OpenLoopLqReference(span.LqProblem()).Fisher(), expected, 1e-9);
  // Projected noise costs less: it leaves out what the weights cannot express.
  EXPECT_LT(reference::OpenLoopLqReference(span.LqProblem()).ExplorationCost(),
            reference::OpenLoopLqReference(p).ExplorationCost());
}

TEST(ReachingTask, RejectsBadInputWithTheRuleItBroke) {
  const DmpConstants c;
  const MovementPrimitive dmp(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100);
  EXPECT_EQ(testing::RefusalOf(
                [&] { ReachingTask(dmp, 1.0, 1.0, {}, ForcingExploration::kPerStep, 1.0); }),
            "a reaching task needs finite start and goal that differ, got 1 and 1");
  EXPECT_THROW(ReachingTask(dmp, 0.0, 1.0, {-1.0, 1000.0}, ForcingExploration::kPerStep, 1.0),
               std::invalid_argument);
  EXPECT_THROW(ReachingTask(dmp, 0.0, 1.0, {}, ForcingExploration::kPerStep, 0.0),
               std::invalid_argument);
  RandomEngine engine = RandomStream(1, 0);
  EXPECT_THROW(Task(ForcingExploration::kPerStep).Sample(Eigen::VectorXd::Zero(3), engine),
               std::invalid_argument);
}

TEST(OpenLoopLqReference, RejectsFeaturesTheExplorationCannotIdentify) {
  reference::OpenLoopLqProblem p = Task(ForcingExploration::kFeatureSpan).LqProblem();
  p.L = p.L.leftCols(5).eval();  // span L no longer holds span Φ
  EXPECT_THROW(reference::OpenLoopLqReference{p}, std::invalid_argument);
  p = Task(ForcingExploration::kPerStep).LqProblem();
  p.Q(1, 1) = -1.0;
  EXPECT_THROW(reference::OpenLoopLqReference{p}, std::invalid_argument);
}

}  // namespace reaching_task_test
}  // namespace natgrad
