#include "natgrad/learners/step_rule.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace step_rule_test {

TEST(StepRule, FixedStepScalesTheDirection) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Eigen::VectorXd d = (Eigen::VectorXd(5) << 1, 2, 3, 4, 0.5).finished();
  const Eigen::VectorXd step =
      StepFor({StepRule::Kind::kFixed, 0.1, 1.0, 0.0}, policy, d, Eigen::MatrixXd::Identity(5, 5));
  EXPECT_MATRICES_NEAR(step, 0.1 * d, 1e-15);
}

TEST(StepRule, NormalisedStepHasTheRequestedFisherLength) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Eigen::MatrixXd F = Eigen::Vector<double, 5>(1, 4, 9, 16, 25).asDiagonal();
  const Eigen::VectorXd d = (Eigen::VectorXd(5) << 1, 1, 1, 1, 0.01).finished();
  const Eigen::VectorXd step =
      StepFor({StepRule::Kind::kFisherNormalised, 2.0, 1.0, 0.0}, policy, d, F);
  EXPECT_NEAR(std::sqrt(step.dot(F * step)), 2.0, 1e-12);
}

TEST(StepRule, TrustRegionShortensOnlyLongSteps) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Eigen::MatrixXd F = Eigen::MatrixXd::Identity(5, 5);
  const Eigen::VectorXd d = (Eigen::VectorXd(5) << 3, 0, 4, 0, 0).finished();  // |d| = 5
  const StepRule rule{StepRule::Kind::kFixed, 1.0, 1.0, 2.0};
  EXPECT_NEAR(StepFor(rule, policy, d, F).norm(), 2.0, 1e-12);
  EXPECT_NEAR(StepFor(rule, policy, 0.1 * d, F).norm(), 0.5, 1e-12);
}

TEST(StepRule, EtaMovesAtMostMaxEtaStepAndStaysBounded) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();  // η = 0
  const Eigen::VectorXd d = (Eigen::VectorXd(5) << 0, 0, 0, 0, -100).finished();
  const Eigen::VectorXd step =
      StepFor({StepRule::Kind::kFixed, 1.0, 1.0, 0.0}, policy, d, Eigen::MatrixXd::Identity(5, 5));
  EXPECT_DOUBLE_EQ(step(4), -1.0);  // θ − Δθ raises η by 1, not by 100
  const GaussianLinearPolicy saturated(Eigen::RowVector4d::Zero(),
                                       Eigen::VectorXd::Constant(1, 29.5), kPaperSigmaMin);
  const Eigen::VectorXd capped = StepFor({StepRule::Kind::kFixed, 1.0, 1.0, 0.0}, saturated, d,
                                         Eigen::MatrixXd::Identity(5, 5));
  EXPECT_DOUBLE_EQ(29.5 - capped(4), kMaxAbsEta);
}

TEST(StepRule, RefusesADegenerateMetric) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  EXPECT_THROW(StepFor({StepRule::Kind::kFisherNormalised, 1.0, 1.0, 0.0}, policy,
                       Eigen::VectorXd::Zero(5), Eigen::MatrixXd::Identity(5, 5)),
               std::invalid_argument);
}

}  // namespace step_rule_test
}  // namespace natgrad
