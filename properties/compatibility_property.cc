// Compatible function approximation (eqs. 13–17, 22) on random LQ problems with one action.
#include <cmath>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/reference/discounted_lq_reference.h"
#include "support/generators.h"
#include "support/quadrature.h"

namespace natgrad::properties {
namespace {

constexpr double kRoundOff = 1e-8;  // closed forms vs quadrature, relative

verify::LqCase OneActionProblem() { return *GenDiscountableLq(5, 1); }

RC_GTEST_PROP(Compatibility, AdvantageLiesInTheSpanOfTheScore, ()) {
  // A^π(x, u) = ∇log π(u|x)ᵀ w exactly, w = (1−γ)F⁻¹∇J, at a random (x, u).
  const verify::LqCase p = OneActionProblem();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  RandomEngine engine = RandomStream(*rc::gen::arbitrary<std::uint64_t>(), 0);
  const Eigen::VectorXd x = StandardNormalVector(p.system.state_dim(), engine);
  const Eigen::VectorXd u = StandardNormalVector(1, engine) * 3.0;
  const double advantage = ref.A(x, u);
  RC_ASSERT(std::abs(advantage - p.policy.Score(x, u).dot(ref.CompatibleWeights())) <=
            kRoundOff * std::max(1.0, std::abs(advantage)));
}

RC_GTEST_PROP(Compatibility, FisherTimesWIsTheScaledGradient, ()) {
  // Eq. 17 in natgrad's normalisation: F w = (1−γ)∇J.
  const verify::LqCase p = *GenDiscountableLq();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  const Eigen::VectorXd lhs = ref.Fisher() * ref.CompatibleWeights();
  const Eigen::VectorXd rhs = (1.0 - p.system.gamma()) * ref.Gradient();
  RC_ASSERT((lhs - rhs).norm() <= kRoundOff * rhs.norm());
}

RC_GTEST_PROP(Compatibility, LeastSquaresWeightsAreTheClosedForm, ()) {
  // w = argmin E_{d^π,π}[(∇log πᵀw − A^π)²] = F⁻¹ E[∇log π A^π]: the action integral by
  // quadrature, the state integral exactly by sigma points matching d^π's first two moments
  // (the integrand is quadratic in x), against the Lyapunov-based closed form.
  const verify::LqCase p = OneActionProblem();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  const Eigen::Index n = p.system.state_dim();
  const Eigen::VectorXd m = ref.StateMean();
  const Eigen::MatrixXd L =
      Eigen::MatrixXd((ref.StateSecondMoment() - m * m.transpose()).llt().matrixL());
  Eigen::VectorXd projection = Eigen::VectorXd::Zero(p.policy.ParameterCount());
  for (Eigen::Index i = 0; i < n; ++i) {
    for (const double sign : {-1.0, 1.0}) {
      const Eigen::VectorXd x = m + sign * std::sqrt(static_cast<double>(n)) * L.col(i);
      projection += ExpectOverAction(p.policy, x,
                                     [&](const Eigen::VectorXd& u) {
                                       return Eigen::MatrixXd(p.policy.Score(x, u) * ref.A(x, u));
                                     })
                        .col(0) /
                    (2.0 * n);
    }
  }
  const Eigen::VectorXd w = ref.Fisher().ldlt().solve(projection);
  RC_ASSERT((w - ref.CompatibleWeights()).norm() <= 1e-6 * ref.CompatibleWeights().norm());
}

RC_GTEST_PROP(Compatibility, BaselineDoesNotChangeThePolicyGradientTerm, ()) {
  // E_π[∇log π (Q^π(x, u) − b(x))] is the same for b = 0 and any b(x) (eq. 12).
  const verify::LqCase p = OneActionProblem();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  RandomEngine engine = RandomStream(*rc::gen::arbitrary<std::uint64_t>(), 0);
  const Eigen::VectorXd x = StandardNormalVector(p.system.state_dim(), engine);
  const double b = 100.0 * StandardNormalVector(1, engine)(0);
  const auto term = [&](double baseline) -> Eigen::VectorXd {  // a copy, not a view of a temporary
    return ExpectOverAction(
               p.policy, x,
               [&](const Eigen::VectorXd& u) {
                 return Eigen::MatrixXd(p.policy.Score(x, u) * (ref.Q(x, u) - baseline));
               })
        .col(0);
  };
  const Eigen::VectorXd without = term(0.0), with = term(b);
  const double scale = std::max(1.0, std::abs(b) + std::abs(ref.V(x))) *
                       p.policy.PointFisher(x).diagonal().cwiseSqrt().maxCoeff();
  RC_ASSERT((without - with).cwiseAbs().maxCoeff() <= kRoundOff * scale);
}

}  // namespace
}  // namespace natgrad::properties
