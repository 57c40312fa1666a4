// Section 3.1, G = F: the Fisher information of the trajectory distribution equals the
// all-action matrix, in both forms, and the point Fisher matrix of eq. 19 is the action
// integral of the score's outer product and of the negative Hessian.
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/sample_size.h"
#include "support/lq_generators.h"
#include "support/quadrature.h"

namespace natgrad::properties {
namespace {

// The two statistical properties below run max_success = 200 cases each: 400 assertions
// share 1e-4 of the suite's false-failure budget.
const double kRate = verify::BonferroniRate(1e-4, 400);
constexpr double kQuadratureTolerance = 1e-8;  // relative, 61-point Gauss–Kronrod

verify::EpisodicLqProblem SmallProblem(const LqCase& c, int horizon) {
  verify::RandomLqProblem p = c.Draw();
  return {std::move(p.system), std::move(p.policy), horizon};
}

verify::UnbiasedCheckOptions Options(std::uint64_t seed) {
  // 100 batches > the at most 36 tested entries of an 8-parameter F_N.
  return {.batches = 100, .episodes_per_batch = 10, .false_failure_rate = kRate, .seed = seed};
}

RC_GTEST_PROP(GEqualsF, OuterProductOfTheTrajectoryScore, ()) {
  // E[∇log p(τ) ∇log p(τ)ᵀ] with ∇log p(τ) = Σ_t ∇log π(u_t|x_t) (eq. 24) equals F_N.
  const LqCase c = *GenLqCase(3, 2);
  const int horizon = *rc::gen::inRange(0, 8);
  const auto result = verify::CheckFisherUnbiased(
      [](const Episode& e, const GaussianLinearPolicy& policy) {
        Eigen::VectorXd score = Eigen::VectorXd::Zero(policy.ParameterCount());
        for (std::size_t t = 0; t < e.costs.size(); ++t) score += policy.Score(e.states[t], e.actions[t]);
        return Eigen::MatrixXd(score * score.transpose());
      },
      SmallProblem(c, horizon), Options(*rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(!result.rejected);
}

RC_GTEST_PROP(GEqualsF, NegativeHessianOfTheTrajectoryLogDensity, ()) {
  // −E[∇² log p(τ)] = −E[Σ_t ∇² log π(u_t|x_t)] (eq. 23–25) equals F_N.
  const LqCase c = *GenLqCase(3, 2);
  const int horizon = *rc::gen::inRange(0, 8);
  const auto result = verify::CheckFisherUnbiased(
      [](const Episode& e, const GaussianLinearPolicy& policy) {
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
        for (std::size_t t = 0; t < e.costs.size(); ++t) H -= policy.ScoreHessian(e.states[t], e.actions[t]);
        return H;
      },
      SmallProblem(c, horizon), Options(*rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(!result.rejected);
}

RC_GTEST_PROP(PointFisher, IsTheActionIntegralInBothForms, ()) {
  const LqCase c = *GenLqCase();
  LqCase one_action = c;
  one_action.options.action_dim = 1;
  const verify::RandomLqProblem p = one_action.Draw();
  RandomEngine engine = RandomStream(c.seed, 1);
  const Eigen::VectorXd x = StandardNormalVector(p.policy.state_dim(), engine);
  const Eigen::MatrixXd closed = p.policy.PointFisher(x);
  const Eigen::MatrixXd outer = ExpectOverAction(p.policy, x, [&](const Eigen::VectorXd& u) {
    const Eigen::VectorXd s = p.policy.Score(x, u);
    return Eigen::MatrixXd(s * s.transpose());
  });
  const Eigen::MatrixXd hessian = ExpectOverAction(p.policy, x, [&](const Eigen::VectorXd& u) {
    return Eigen::MatrixXd(-p.policy.ScoreHessian(x, u));
  });
  RC_ASSERT((outer - closed).norm() <= kQuadratureTolerance * closed.norm());
  RC_ASSERT((hessian - closed).norm() <= kQuadratureTolerance * closed.norm());
}

RC_GTEST_PROP(Score, HasMeanZero, ()) {
  // ∫ π ∇log π du = ∫ ∇π du = 0 (section 2.2), relative to the score's scale √diag F(θ, x).
  LqCase c = *GenLqCase();
  c.options.action_dim = 1;
  const verify::RandomLqProblem p = c.Draw();
  RandomEngine engine = RandomStream(c.seed, 2);
  const Eigen::VectorXd x = StandardNormalVector(p.policy.state_dim(), engine);
  const Eigen::MatrixXd mean = ExpectOverAction(p.policy, x, [&](const Eigen::VectorXd& u) {
    return Eigen::MatrixXd(p.policy.Score(x, u));
  });
  const Eigen::VectorXd scale = p.policy.PointFisher(x).diagonal().cwiseSqrt();
  RC_ASSERT(mean.col(0).cwiseAbs().maxCoeff() <= kQuadratureTolerance * scale.maxCoeff());
}

}  // namespace
}  // namespace natgrad::properties
