#include "natgrad/estimators/finite_difference.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace finite_difference_test {

TEST(FiniteDifference, ApproachesTheClosedFormGradient) {
  // Provenance: a random 3-state, 1-action system of closed-loop radius 0.5, N = 20,
  // 25 600 perturbations of s = 0.01. The pathwise noise left by common random numbers is
  // heavy (measured relative error 5 % at 6 400, 1.8 % at 25 600, 0.9 % at 102 400
  // perturbations); 5 % covers it and the O(s²) bias (≈ 0.5 % at this s).
  RandomEngine problem_engine = RandomStream(95, 0);
  const verify::RandomLqProblem p = verify::DrawRandomLqProblem(
      {.state_dim = 3, .action_dim = 1, .gamma = 0.9, .discounted_radius = 0.5}, problem_engine);
  RandomEngine engine = RandomStream(96, 0);
  const GradientEstimate g = EstimateFiniteDifference(
      p.system, p.policy, {.perturbations = 25600, .step = 0.01, .horizon = 20}, engine);
  const Eigen::VectorXd exact =
      reference::FiniteHorizonLqReference(p.system, p.policy, 20).Gradient();
  EXPECT_MATRICES_NEAR(g.gradient, exact, 0.05);
  EXPECT_EQ(g.diagnostics.samples, 51200);
  EXPECT_THROW(EstimateFiniteDifference(p.system, p.policy, {.perturbations = 2}, engine),
               std::invalid_argument);
}

}  // namespace finite_difference_test
}  // namespace natgrad
