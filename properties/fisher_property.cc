// Section 3.1, G = F: the Fisher information of the trajectory distribution equals the
// all-action matrix, in both forms, and the point Fisher matrix of eq. 19 is the action
// integral of the score's outer product and of the negative Hessian.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/math/stein_equation.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/lq_quantities.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/sample_size.h"
#include "support/generators.h"
#include "support/quadrature.h"

namespace natgrad::properties {
namespace {

// The three statistical properties below run max_success = 200 cases each: 600 assertions
// share 1e-4 of the suite's false-failure budget.
const double kRate = verify::BonferroniRate(1e-4, 600);
constexpr double kQuadratureTolerance = 1e-8;  // relative, 61-point Gauss–Kronrod

verify::EpisodicLqProblem SmallProblem(int horizon) {
  const verify::LqCase p = *GenDiscountableLq(3, 2);
  return {p.system, p.policy, horizon};
}

verify::UnbiasedCheckOptions Options(std::uint64_t seed) {
  // 100 batches > the at most 36 tested entries of an 8-parameter F_N.
  return {.batches = 100, .episodes_per_batch = 10, .false_failure_rate = kRate, .seed = seed};
}

RC_GTEST_PROP(GEqualsF, OuterProductOfTheTrajectoryScore, ()) {
  // E[∇log p(τ) ∇log p(τ)ᵀ] with ∇log p(τ) = Σ_t ∇log π(u_t|x_t) (eq. 24) equals F_N.
  const int horizon = *rc::gen::inRange(0, 8);
  const auto result = verify::CheckFisherUnbiased(
      [](const Episode& e, const GaussianLinearPolicy& policy) {
        Eigen::VectorXd score = Eigen::VectorXd::Zero(policy.ParameterCount());
        for (std::size_t t = 0; t < e.costs.size(); ++t)
          score += policy.Score(e.states[t], e.actions[t]);
        return Eigen::MatrixXd(score * score.transpose());
      },
      SmallProblem(horizon), Options(*rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(!result.rejected);
}

RC_GTEST_PROP(GEqualsF, NegativeHessianOfTheTrajectoryLogDensity, ()) {
  // −E[∇² log p(τ)] = −E[Σ_t ∇² log π(u_t|x_t)] (eq. 23–25) equals F_N.
  const int horizon = *rc::gen::inRange(0, 8);
  const auto result = verify::CheckFisherUnbiased(
      [](const Episode& e, const GaussianLinearPolicy& policy) {
        Eigen::MatrixXd H = Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
        for (std::size_t t = 0; t < e.costs.size(); ++t)
          H -= policy.ScoreHessian(e.states[t], e.actions[t]);
        return H;
      },
      SmallProblem(horizon), Options(*rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(!result.rejected);
}

RC_GTEST_PROP(GEqualsF, DiscountedWeightingGivesTheInfiniteHorizonFisher, ()) {
  // Eq. 26: (1−γ)·E[Σ_t γ^t ∇log π_t ∇log π_tᵀ] → F(θ) over the normalised d^π. With γ ≤ 0.6
  // and N = 40 the truncated tail γ^41 < 1e-9 is far below what the test can see.
  const verify::LqCase lq = *GenDiscountableLq(3, 2, {0.5, 0.2, 0.8, 0.9}, {0.6, 0.3});
  const Eigen::MatrixXd F = reference::DiscountedLqReference(lq.system, lq.policy).Fisher();
  const double gamma = lq.system.gamma();
  const verify::EpisodicLqProblem problem{lq.system, lq.policy, 40};
  const auto result = verify::CheckFisherMean(
      [gamma](const Episode& e, const GaussianLinearPolicy& policy) {
        Eigen::MatrixXd G = Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
        double weight = 1.0 - gamma;
        for (std::size_t t = 0; t < e.costs.size(); ++t, weight *= gamma) {
          const Eigen::VectorXd s = policy.Score(e.states[t], e.actions[t]);
          G += weight * s * s.transpose();
        }
        return G;
      },
      problem, F, Options(*rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(!result.rejected);
}

RC_GTEST_PROP(GEqualsF, TimeAverageConvergesToTheStationaryFisher, ()) {
  // Eq. 25 (average-reward case): F_N/(N + 1) → E_{x~stationary}[F(θ, x)] for a stable closed
  // loop, the stationary moment X_∞ = A_K X_∞ A_Kᵀ + W from the Stein solver. The gap is
  // Σ_t (X_t − X_∞)/(N + 1) = O(1/N): quadrupling N must cut it by 4 (to 10 % for the
  // geometric transient).
  // √γ·ρ ≤ 0.4 with γ ≥ 0.3 gives ρ ≤ 0.73.
  const verify::LqCase p = *GenDiscountableLq(4, 2, {0.4, 0.2});
  const reference::ClosedLoop loop(p.system, p.policy);
  const Eigen::MatrixXd X = SolveStein(loop.A_K, loop.W).X;
  const Eigen::MatrixXd stationary = p.policy.StateMomentFisher(X, 1.0);
  const auto gap = [&](int horizon) {
    return (reference::FiniteHorizonLqReference(p.system, p.policy, horizon).Fisher() /
                (horizon + 1.0) -
            stationary)
        .norm();
  };
  const double at_500 = gap(500), at_2000 = gap(2000);
  RC_ASSERT(at_2000 <= 0.275 * at_500 + 1e-12 * stationary.norm());
}

RC_GTEST_PROP(PointFisher, IsTheActionIntegralInBothForms, ()) {
  const verify::LqCase p = *GenDiscountableLq(5, 1);
  RandomEngine engine = RandomStream(p.seed, 1);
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
  const verify::LqCase p = *GenDiscountableLq(5, 1);
  RandomEngine engine = RandomStream(p.seed, 2);
  const Eigen::VectorXd x = StandardNormalVector(p.policy.state_dim(), engine);
  const Eigen::MatrixXd mean = ExpectOverAction(
      p.policy, x, [&](const Eigen::VectorXd& u) { return Eigen::MatrixXd(p.policy.Score(x, u)); });
  const Eigen::VectorXd scale = p.policy.PointFisher(x).diagonal().cwiseSqrt();
  RC_ASSERT(mean.col(0).cwiseAbs().maxCoeff() <= kQuadratureTolerance * scale.maxCoeff());
}

}  // namespace
}  // namespace natgrad::properties
