// Example-based tests of the Gaussian basis and the movement primitive (docs/dmp.md).
#include "natgrad/dmp/movement_primitive.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace movement_primitive_test {

// Sums and products of O(1) numbers over ≤ 10⁵ steps: round-off stays below this.
constexpr double kRoundOff = 1e-11;

MovementPrimitive Primitive(double tau, double dt, int steps,
                            DmpIntegrator integrator = DmpIntegrator::kSemiImplicitEuler,
                            DmpConstants c = {}) {
  return MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), tau, dt, steps,
                           integrator);
}

Eigen::VectorXd SomeWeights() {
  Eigen::VectorXd w(10);
  w << 10, -40, 80, 150, -200, 300, -500, 800, 1000, -1500;
  return w;
}

// y(k·dt), k = 0 … N, of the continuous primitive (f(x(t)) with the phase exact) by classical
// Runge–Kutta at 500 steps per dt, whose error (~1e-13 here) is far below the integrators'.
std::vector<double> OdePositions(const MovementPrimitive& p, double y0, double g,
                                 const Eigen::VectorXd& w) {
  const DmpConstants& c = p.constants();
  const double tau = p.tau();
  const auto rate = [&](double t, const Eigen::Vector2d& s) {
    const double f = (g - y0) * p.basis().Features(std::exp(-c.alpha_x * t / tau)).dot(w);
    return Eigen::Vector2d(s(1) / tau, (c.alpha_z * (c.beta_z * (g - s(0)) - s(1)) + f) / tau);
  };
  constexpr int kSubsteps = 500;
  const double h = p.dt() / kSubsteps;
  Eigen::Vector2d s(y0, 0.0);
  std::vector<double> positions{y0};
  for (int k = 0; k < p.steps(); ++k) {
    for (int j = 0; j < kSubsteps; ++j) {
      const double t = k * p.dt() + j * h;
      const Eigen::Vector2d k1 = rate(t, s), k2 = rate(t + h / 2, s + h / 2 * k1),
                            k3 = rate(t + h / 2, s + h / 2 * k2), k4 = rate(t + h, s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    positions.push_back(s(0));
  }
  return positions;
}

TEST(GaussianBasis, EvenlyTimedCentresArePassedAtEvenTimes) {
  const GaussianBasis basis = GaussianBasis::EvenlyTimed(5, 2.0, 1.0);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(std::log(basis.centres()(i)), -2.0 * i / 4.0, 1e-15);
  // h_i = overlap/(c_{i+1} − c_i)²; the last repeats the one before.
  const double gap = basis.centres()(1) - basis.centres()(0);
  EXPECT_NEAR(basis.widths()(0) * gap * gap, 1.0, 1e-12);
  EXPECT_EQ(basis.widths()(4), basis.widths()(3));
}

TEST(GaussianBasis, NeighboursCrossWhereTheirGapsSay) {
  // Each kernel is sized to the gap on its later side, so neighbours i, i + 1 cross at
  // exp(−1/(1 + r)²), r = exp(−α_x/(n − 1)) the ratio of consecutive gaps: 0.599 for the first
  // eight pairs of the experiments' basis and e^{−1/4} = 0.779 for the last (equal widths),
  // found here by bisection of ψ_i − ψ_{i+1} between the centres (to 1e-12).
  const double alpha_x = 25.0 / 3.0;
  const GaussianBasis basis = GaussianBasis::EvenlyTimed(10, alpha_x);
  const auto psi = [&](int j, double x) {
    const double d = x - basis.centres()(j);
    return std::exp(-basis.widths()(j) * d * d);
  };
  const double r = std::exp(-alpha_x / 9.0);
  for (int i = 0; i + 1 < 10; ++i) {
    double later = basis.centres()(i + 1), earlier = basis.centres()(i);
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double middle = 0.5 * (later + earlier);
      (psi(i, middle) > psi(i + 1, middle) ? earlier : later) = middle;
    }
    const double height = psi(i, later);
    EXPECT_NEAR(height, i < 8 ? std::exp(-1.0 / ((1.0 + r) * (1.0 + r))) : std::exp(-0.25), 1e-12)
        << i;
    EXPECT_NEAR(height, i < 8 ? 0.599 : 0.779, 5e-4) << i;
  }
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
  for (DmpIntegrator integrator : {DmpIntegrator::kSemiImplicitEuler, DmpIntegrator::kExactHold}) {
    const MovementPrimitive dmp = Primitive(0.5, 0.005, 100, integrator);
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
}

TEST(MovementPrimitive, ExactHoldIsTheCriticallyDampedResponseAtAnyStep) {
  // f = 0, β_z = α_z/4: y − g = (y_0 − g)(1 + ωt)e^{−ωt} and q̇ = −(y_0 − g)ω²t e^{−ωt},
  // ω = α_z/(2τ), at dt = 1, 5 and 20 ms over 2τ. Round-off only: 1e-12 of the reach (and of
  // the reach's peak speed, 9.2 /s here).
  const double tau = 0.5, y0 = 1.0, g = 0.2, omega = 25.0 / (2.0 * tau);
  for (const double dt : {0.001, 0.005, 0.02}) {
    const int steps = static_cast<int>(std::lround(2.0 * tau / dt));
    const DmpTrajectory tr = Primitive(tau, dt, steps, DmpIntegrator::kExactHold)
                                 .Rollout(y0, g, Eigen::VectorXd::Zero(10));
    for (int k = 0; k <= steps; ++k) {
      const double t = k * dt, decay = std::exp(-omega * t);
      EXPECT_NEAR(tr.position(k), g + (y0 - g) * (1.0 + omega * t) * decay, 1e-12) << dt;
      EXPECT_NEAR(tr.velocity(k), -(y0 - g) * omega * omega * t * decay, 1e-11) << dt;
    }
  }
}

TEST(MovementPrimitive, ExactHoldStepIsTheMatrixExponential) {
  // Van Loan's block form, exp([Nh, bh; 0, 0]) = [E, N⁻¹(E − I)b; 0, 1] with h = dt/τ, by
  // Eigen's scaling-and-squaring Padé exponential: an independent route to the closed form, for
  // critically damped (β_z = α_z/4), over-damped (α_z/8) and under-damped (α_z/2) constants at
  // steps of 1 and 20 ms. Both are accurate to round-off: 1e-13.
  for (const double beta_z : {25.0 / 4.0, 25.0 / 8.0, 25.0 / 2.0}) {
    for (const double dt : {0.001, 0.02}) {
      const DmpConstants c{.alpha_z = 25.0, .beta_z = beta_z, .alpha_x = 25.0 / 3.0};
      const MovementPrimitive dmp = Primitive(0.5, dt, 10, DmpIntegrator::kExactHold, c);
      const double h = dt / dmp.tau();
      Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
      block.topLeftCorner<2, 2>() << 0.0, h, -c.alpha_z * beta_z * h, -c.alpha_z * h;
      block(1, 2) = h;
      const Eigen::Matrix3d exponential = block.exp();
      const Eigen::Matrix2d E = exponential.topLeftCorner(2, 2);
      const Eigen::Vector2d B = exponential.topRightCorner(2, 1);
      EXPECT_MATRICES_NEAR(dmp.TransitionMatrix(), E, 1e-13);
      EXPECT_MATRICES_NEAR(dmp.InputMatrix(), B, 1e-13);
    }
  }
}

TEST(MovementPrimitive, ConvergesToTheOdeAtEachIntegratorsOrder) {
  // Weights of both signs up to 1500 (forcing ~10³) against the Runge–Kutta solution of the
  // ODE, the largest position error at the 5 ms samples over τ = 0.5 s, for dt = 5, 2.5 and
  // 1.25 ms: the measured order log₂(e(dt)/e(dt/2)) is 1 for semi-implicit Euler and 2 for the
  // exact hold (its forcing held at each step's midpoint), each within 0.1.
  const double tau = 0.5, y0 = 0.0, g = 1.0;
  const std::vector<double> ode = OdePositions(Primitive(tau, 0.005, 100), y0, g, SomeWeights());
  for (const auto& [integrator, order] :
       {std::pair{DmpIntegrator::kSemiImplicitEuler, 1.0}, {DmpIntegrator::kExactHold, 2.0}}) {
    std::vector<double> errors;
    for (const int refinement : {1, 2, 4}) {
      const DmpTrajectory tr = Primitive(tau, 0.005 / refinement, 100 * refinement, integrator)
                                   .Rollout(y0, g, SomeWeights());
      double error = 0.0;
      for (int k = 0; k <= 100; ++k) {
        error = std::max(error, std::abs(tr.position(refinement * k) - ode[k]));
      }
      errors.push_back(error);
    }
    for (std::size_t i = 0; i + 1 < errors.size(); ++i) {
      EXPECT_NEAR(std::log2(errors[i] / errors[i + 1]), order, 0.1)
          << "errors " << errors[i] << ", " << errors[i + 1];
      std::cout << "errors " << errors[i] << " -> " << errors[i + 1] << "\n";
    }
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
  const DmpTrajectory tr = dmp.Rollout(0.0, 1.0, SomeWeights());
  for (int k = 0; k < 100; ++k) {
    EXPECT_NEAR((tr.velocity(k + 1) - tr.velocity(k)) / dmp.dt(), tr.acceleration(k),
                1e-9 * std::max(1.0, std::abs(tr.acceleration(k))));
  }
}

}  // namespace movement_primitive_test
}  // namespace natgrad
