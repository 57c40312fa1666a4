// Multiplying the costs (Q, R) by c multiplies J, ∇J, J_N, ∇J_N and the Riccati P by c and
// leaves the optimal gain K* and the Fisher matrix unchanged, for every c in 1e-12 … 1e12
// (all the closed forms are linear in the costs; K* = argmin is invariant). Before the cost
// balancing of the Riccati solver, (Q, R) × 1e6 were refused as having no stabilising
// solution; before relative definiteness tests, R × 1e-10 was refused as not definite.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

// The closed forms are linear in (Q, R); scaling by a c that is not a power of two changes
// the rounding of each product, amplified by the Stein solves' conditioning: 1e-10 relative.
constexpr double kLinearTolerance = 1e-10;
// K* from two Riccati solves, each with relative residual ≤ 1e-13 typically and at most
// kMaxRelativeResidual; the gain's sensitivity to the residual is moderate here.
constexpr double kGainTolerance = 1e-8;

double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

LinearQuadraticSystem WithCostsScaled(const LinearQuadraticSystem& s, double c) {
  return LinearQuadraticSystem(s.A(), s.B(), c * s.Q(), c * s.R(), s.Sigma0(), s.SigmaT(), s.mu0(),
                               s.gamma());
}

RC_GTEST_PROP(CostScaling, ClosedFormsScaleWithTheCostsAndTheOptimalGainDoesNot, ()) {
  const double c = std::pow(10.0, *rc::gen::element(-12, -9, -6, -3, -1, 0, 1, 3, 6, 9, 12));
  const verify::LqCase p = *GenDiscountableLq();
  const LinearQuadraticSystem scaled = WithCostsScaled(p.system, c);

  const reference::DiscountedLqReference one(p.system, p.policy), many(scaled, p.policy);
  RC_ASSERT(std::abs(many.J() - c * one.J()) <= kLinearTolerance * c * std::abs(one.J()));
  RC_ASSERT(RelativeDifference(many.Gradient(), c * one.Gradient()) <= kLinearTolerance);
  RC_ASSERT(RelativeDifference(many.Fisher(), one.Fisher()) <= kLinearTolerance);

  const int horizon = *rc::gen::inRange(0, 30);
  const reference::FiniteHorizonLqReference one_n(p.system, p.policy, horizon),
      many_n(scaled, p.policy, horizon);
  RC_ASSERT(std::abs(many_n.J() - c * one_n.J()) <= kLinearTolerance * c * std::abs(one_n.J()));
  RC_ASSERT(RelativeDifference(many_n.Gradient(), c * one_n.Gradient()) <= kLinearTolerance);

  const reference::RiccatiSolution optimum = reference::SolveDiscountedRiccati(p.system);
  const reference::RiccatiSolution scaled_optimum = reference::SolveDiscountedRiccati(scaled);
  RC_ASSERT(RelativeDifference(scaled_optimum.K, optimum.K) <= kGainTolerance);
  RC_ASSERT(RelativeDifference(scaled_optimum.P, c * optimum.P) <= kGainTolerance);
  RC_ASSERT(scaled_optimum.relative_residual <= reference::kMaxRelativeResidual);
}

}  // namespace
}  // namespace natgrad::properties
