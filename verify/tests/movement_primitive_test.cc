// Example-based tests of the Gaussian basis and the movement primitive (docs/dmp.md).
#include "natgrad/dmp/movement_primitive.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace {

// Sums and products of O(1) numbers over ≤ 10⁵ steps: round-off stays below this.
constexpr double kRoundOff = 1e-11;

MovementPrimitive Primitive(double tau, double dt, int steps) {
  const DmpConstants c;
  return MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), tau, dt, steps);
}

TEST(GaussianBasis, EvenlyTimedCentresArePassedAtEvenTimes) {
  const GaussianBasis basis = GaussianBasis::EvenlyTimed(5, 2.0, 1.0);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(std::log(basis.centres()(i)), -2.0 * i / 4.0, 1e-15);
  // h_i = overlap/(c_{i+1} − c_i)²; the last repeats the one before.
  const double gap = basis.centres()(1) - basis.centres()(0);
  EXPECT_NEAR(basis.widths()(0) * gap * gap, 1.0, 1e-12);
  EXPECT_EQ(basis.widths()(4), basis.widths()(3));
}

TEST(GaussianBasis, NormalisedFeaturesSumToThePhase) {
  // Σ_i ψ_i x/Σ_j ψ_j = x exactly: the forcing term of equal weights w is (g − y_0)·w·x.
  const GaussianBasis basis = GaussianBasis::EvenlyTimed(10, 25.0 / 3.0);
  for (double x : {1.0, 0.5, 1e-2, 1e-4}) EXPECT_NEAR(basis.Features(x).sum(), x, 1e-15);
}

TEST(GaussianBasis, RejectsBadInputWithTheRuleItBroke) {
  EXPECT_THROW(GaussianBasis::EvenlyTimed(1, 1.0), std::invalid_argument);
  EXPECT_EQ(testing::RefusalOf(
                [&] { GaussianBasis(Eigen::Vector2d(0.5, 1.5), Eigen::Vector2d(1.0, 1.0)); }),
            "basis centre c_1 = 1.5 is not in (0, 1]");
  EXPECT_EQ(testing::RefusalOf(
                [&] { GaussianBasis(Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(1.0, -2.0)); }),
            "basis width h_1 must be finite and > 0, got -2");
  EXPECT_THROW(GaussianBasis::EvenlyTimed(3, 1.0).Features(0.0), std::invalid_argument);
}

TEST(MovementPrimitive, RejectsBadInputWithTheRuleItBroke) {
  EXPECT_EQ(testing::RefusalOf([&] { Primitive(-0.5, 0.005, 100); }),
            "movement duration tau must be finite and > 0, got -0.5");
  EXPECT_THROW(Primitive(0.5, 0.005, 0), std::invalid_argument);
  EXPECT_THROW(Primitive(0.5, 0.005, 10).Rollout(0.0, 1.0, Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
  Eigen::VectorXd forcing = Eigen::VectorXd::Zero(11);
  forcing(4) = NAN;
  EXPECT_THROW(Primitive(0.5, 0.005, 10).RolloutForcing(0.0, 1.0, forcing), std::invalid_argument);
}

TEST(MovementPrimitive, TransitionMatricesReproduceTheRollout) {
  // Two routes to the same states: the scalar step of RolloutForcing, and s_{k+1} = As_k + Bf_k.
  const MovementPrimitive dmp = Primitive(0.5, 0.005, 100);
  const Eigen::VectorXd forcing = 50.0 * Eigen::VectorXd::LinSpaced(101, -1.0, 1.0).array().sin();
  const double y0 = 0.3, g = -0.4;
  const DmpTrajectory trajectory = dmp.RolloutForcing(y0, g, forcing);
  Eigen::Vector2d s(y0 - g, 0.0);
  for (int k = 0; k < 100; ++k) {
    s = dmp.TransitionMatrix() * s + dmp.InputMatrix() * forcing(k);
    EXPECT_NEAR(s(0) + g, trajectory.position(k + 1), kRoundOff);
    EXPECT_NEAR(s(1) / dmp.tau(), trajectory.velocity(k + 1), 1e3 * kRoundOff);
  }
}

TEST(MovementPrimitive, ZeroWeightsConvergeAtFirstOrderToTheCriticallyDampedResponse) {
  // With f = 0, β_z = α_z/4: y(t) − g = (y_0 − g)(1 + ωt)e^{−ωt}, ω = α_z/(2τ). Semi-implicit
  // Euler is first order: halving dt halves the largest error (ratio 2 ± 0.1).
  const double tau = 0.5, y0 = 1.0, g = 0.2, omega = 25.0 / (2.0 * tau);
  double previous_error = 0.0;
  for (int steps : {1000, 2000, 4000}) {
    const MovementPrimitive dmp = Primitive(tau, tau / steps, steps);
    const DmpTrajectory trajectory = dmp.Rollout(y0, g, Eigen::VectorXd::Zero(10));
    double error = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double t = k * dmp.dt();
      const double closed = g + (y0 - g) * (1.0 + omega * t) * std::exp(-omega * t);
      error = std::max(error, std::abs(trajectory.position(k) - closed));
    }
    if (previous_error > 0.0) {
      EXPECT_NEAR(previous_error / error, 2.0, 0.1);
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 2e-3);
}

TEST(MovementPrimitive, AccelerationIsTheTransformationSystem) {
  // q̈_d = (α_z(β_z(g − y) − z) + f)/τ², and it integrates the velocity: (q̇_{k+1} − q̇_k)/dt is
  // q̈_d at k (the semi-implicit step's velocity update).
  const MovementPrimitive dmp = Primitive(0.5, 0.005, 100);
  Eigen::VectorXd w(10);
  w << 10, -40, 80, 150, -200, 300, -500, 800, 1000, -1500;
  const DmpTrajectory tr = dmp.Rollout(0.0, 1.0, w);
  for (int k = 0; k < 100; ++k) {
    EXPECT_NEAR((tr.velocity(k + 1) - tr.velocity(k)) / dmp.dt(), tr.acceleration(k),
                1e-9 * std::max(1.0, std::abs(tr.acceleration(k))));
  }
}

}  // namespace
}  // namespace natgrad
