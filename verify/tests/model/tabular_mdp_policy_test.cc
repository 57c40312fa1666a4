#include "natgrad/model/tabular_mdp_policy.h"

#include <limits>

#include <gtest/gtest.h>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/neural_mdp_policy.h"
#include "support/refusal.h"

namespace natgrad {
namespace tabular_mdp_policy_test {

// ∇π/π after ∇π = π∇log π: two roundings an entry, relative to the column's size.
constexpr double kRoundTripTolerance = 1e-14;
constexpr double kDerivativeTolerance = 1e-8;  // analytic vs Richardson FD of smooth functions

// Provenance: two states, three actions; state 1 never takes action 2.
TabularMdpPolicy TwoStatePolicy() {
  Eigen::MatrixXd pi(2, 3);
  pi << 0.2, 0.3, 0.5, 0.6, 0.4, 0.0;
  Eigen::MatrixXd jacobian(6, 2);
  jacobian << 0.1, -0.2, 0.1, 0.3, -0.2, -0.1,  // state 0: each parameter's column sums to 0
      0.24, -0.1, -0.24, 0.1, 0.0, 0.0;         // state 1: zero gradient where pi = 0
  return TabularMdpPolicy(pi, jacobian);
}

TEST(TabularMdpPolicy, ScoresAreTheJacobianOverTheProbabilitiesAndZeroWhereNeverDrawn) {
  const TabularMdpPolicy policy = TwoStatePolicy();
  EXPECT_EQ(policy.state_count(), 2);
  EXPECT_EQ(policy.action_count(), 3);
  EXPECT_EQ(policy.ParameterCount(), 2);
  EXPECT_EQ(policy.Probabilities(1), Eigen::Vector3d(0.6, 0.4, 0.0));
  const Eigen::MatrixXd scores = policy.Scores(0);
  EXPECT_DOUBLE_EQ(scores(0, 0), 0.1 / 0.2);
  EXPECT_DOUBLE_EQ(scores(1, 2), -0.1 / 0.5);
  EXPECT_EQ(policy.Scores(1).col(2), Eigen::Vector2d::Zero());
  EXPECT_EQ(policy.Score(1, 0), policy.Scores(1).col(0));
}

TEST(TabularMdpPolicy, TabulatingAGibbsPolicyKeepsItsProbabilitiesAndScores) {
  RandomEngine engine = RandomStream(5, 0);
  const verify::RandomMdp r =
      verify::DrawRandomMdp({.states = 7, .actions = 4, .features = 3}, engine);
  const TabularMdpPolicy table = Tabulate(r.policy);
  for (Eigen::Index s = 0; s < 7; ++s) {
    EXPECT_EQ(table.Probabilities(s), r.policy.Probabilities(s));
    EXPECT_MATRICES_NEAR(table.Scores(s), r.policy.Scores(s), kRoundTripTolerance);
  }
}

TEST(TabularMdpPolicy, ANeuralPolicysScoresAreTheDerivativesOfItsLogProbabilities) {
  // The test's own back-propagation (support/neural_mdp_policy.h) against differences of
  // log π: the route every general-policy test below relies on.
  const testing::NeuralMdpPolicy policy = testing::SmallNeuralMdpPolicy(5, 3, 4, 3);
  const Eigen::VectorXd& theta = policy.theta();
  for (Eigen::Index s = 0; s < 5; ++s) {
    for (Eigen::Index a = 0; a < 3; ++a) {
      const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
          [&](const Eigen::VectorXd& t) {
            return std::log(policy.WithTheta(t).Probabilities(s)(a));
          },
          theta);
      EXPECT_MATRICES_NEAR(policy.Score(s, a), fd.gradient, kDerivativeTolerance);
    }
  }
}

TEST(TabularMdpPolicy, RefusesWhatNoPolicyCouldBe) {
  const Eigen::MatrixXd pi = TwoStatePolicy().probabilities();
  const Eigen::MatrixXd J = TwoStatePolicy().jacobian();
  const auto refusal = [](Eigen::MatrixXd p, Eigen::MatrixXd j) {
    return testing::RefusalOf([&] { TabularMdpPolicy(p, j); });
  };
  EXPECT_EQ(refusal(Eigen::MatrixXd(0, 3), Eigen::MatrixXd(0, 2)),
            "probabilities' rows S must be >= 1, got 0");
  EXPECT_EQ(refusal(pi, J.topRows(5)),
            "the Jacobian must have S·A = 6 rows (row s·A + a is the gradient of pi(a|s)) and "
            ">= 1 column, one per parameter, got 5x2");
  Eigen::MatrixXd negative = pi;
  negative.row(0) << -0.1, 0.6, 0.5;
  EXPECT_EQ(refusal(negative, J),
            "pi(.|s) at state 0 must be A = 3 numbers >= 0 that sum to 1, got [-0.1, 0.6, 0.5]");
  Eigen::MatrixXd short_row = pi;
  short_row(1, 1) = 0.39;
  EXPECT_EQ(refusal(short_row, J),
            "pi(.|s) at state 1 must be A = 3 numbers >= 0 that sum to 1, got [0.6, 0.39, 0]");
  Eigen::MatrixXd drifting = J;
  drifting(1, 1) += 1e-3;
  EXPECT_EQ(refusal(pi, drifting),
            "the gradients of pi(.|s) at state 0 must sum to 0 over the actions (the "
            "probabilities sum to 1 at every theta); parameter 1 sums to 0.001");
  Eigen::MatrixXd at_bound = J;
  at_bound(5, 0) = 0.1;
  at_bound(3, 0) -= 0.1;
  EXPECT_EQ(refusal(pi, at_bound),
            "pi(a|s) = 0 at (s, a) = (1, 2) but its gradient is not 0: a probability at its "
            "bound 0 has zero gradient where pi is differentiable (the score would be infinite)");
  Eigen::MatrixXd not_finite = J;
  not_finite(2, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(refusal(pi, not_finite).find("the Jacobian"), std::string::npos);
}

}  // namespace tabular_mdp_policy_test
}  // namespace natgrad
