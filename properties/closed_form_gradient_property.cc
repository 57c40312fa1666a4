// Closed-form gradients agree with Richardson-extrapolated finite differences of the closed-
// form costs on random LQ problems (infinite and finite horizon), and the natural gradient is
// never more than 90° from the vanilla one.
#include <algorithm>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

constexpr double kGradientTolerance = 1e-6;  // natgrad's bound for analytic vs FD

double RelativeError(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

GaussianLinearPolicy WithTheta(const GaussianLinearPolicy& policy, const Eigen::VectorXd& theta) {
  return GaussianLinearPolicy::FromTheta(theta, policy.state_dim(), policy.action_dim(),
                                         policy.sigma_min());
}

RC_GTEST_PROP(ClosedFormGradient, DiscountedMatchesRichardson, ()) {
  const verify::LqCase p = *GenDiscountableLq();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  const auto fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return reference::DiscountedLqReference(p.system, WithTheta(p.policy, theta)).J();
      },
      p.policy.Theta());
  RC_ASSERT(RelativeError(ref.Gradient(), fd.gradient) <= kGradientTolerance);
}

RC_GTEST_PROP(ClosedFormGradient, FiniteHorizonMatchesRichardson, ()) {
  const verify::LqCase p = *GenDiscountableLq();
  const int horizon = *rc::gen::inRange(0, 41);
  const reference::FiniteHorizonLqReference ref(p.system, p.policy, horizon);
  const auto fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return reference::FiniteHorizonLqReference(p.system, WithTheta(p.policy, theta), horizon)
            .J();
      },
      p.policy.Theta());
  RC_ASSERT(RelativeError(ref.Gradient(), fd.gradient) <= kGradientTolerance);
}

RC_GTEST_PROP(ClosedFormGradient, NaturalGradientIsWithinNinetyDegrees, ()) {
  // Section 2.2: ∇Jᵀ F⁻¹ ∇J > 0 for positive definite F.
  const verify::LqCase p = *GenDiscountableLq();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  RC_ASSERT(ref.NaturalGradient().dot(ref.Gradient()) > 0.0);
}

}  // namespace
}  // namespace natgrad::properties
