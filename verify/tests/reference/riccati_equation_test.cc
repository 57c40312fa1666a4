#include "natgrad/reference/riccati_equation.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace riccati_equation_test {

constexpr double kResidualTolerance = 1e-12;       // round-off of the QZ solve plus a Hewer step
constexpr double kPaperGainTolerance = 0.01;       // "within 1 %" of the paper's K*, per component
constexpr double kValueIterationTolerance = 1e-9;  // value iteration stopped at 1e-14 change
// |∇_K J(K*)| against |∇_K J(1.01·K*)|: ∇J is linear near K*, so the 1% offset gives a
// gradient ~1e-2 of the scale, while round-off in K* and the Lyapunov solves gives ~1e-12.
constexpr double kStationarityTolerance = 1e-6;

// Value iteration from P = Q in the Joseph form P ← Q + KᵀRK + γA_KᵀPA_K, K = −γH⁻¹BᵀPA
// (a sum of semi-definite terms, stable where the difference form loses its symmetry): an
// independent, slow route to the DARE solution.
Eigen::MatrixXd ValueIteration(const LinearQuadraticSystem& s) {
  Eigen::MatrixXd P = s.Q();
  for (int k = 0; k < 200000; ++k) {
    const Eigen::MatrixXd H = s.R() + s.gamma() * s.B().transpose() * P * s.B();
    const Eigen::MatrixXd K = -s.gamma() * H.ldlt().solve(s.B().transpose() * P * s.A());
    const Eigen::MatrixXd A_K = s.A() + s.B() * K;
    Eigen::MatrixXd next =
        s.Q() + K.transpose() * s.R() * K + s.gamma() * A_K.transpose() * P * A_K;
    next = 0.5 * (next + next.transpose()).eval();
    const double change = (next - P).norm() / next.norm();
    P = next;
    if (change < 1e-14) break;
  }
  return P;
}

TEST(DiscountedRiccati, ReproducesThePapersGainAtGamma099) {
  // Provenance: section 4.1 gives K ≈ [5.71, 11.3, −82.1, −21.6]; γ = 0.99 reproduces it
  // (docs/conventions.md, "Which γ").
  const RiccatiSolution solution = SolveDiscountedRiccati(CartPole(0.99));
  const Eigen::RowVector4d paper(5.71, 11.3, -82.1, -21.6);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(solution.K(0, j), paper(j), kPaperGainTolerance * std::abs(paper(j)))
        << "component " << j;
  }
  EXPECT_LT(solution.relative_residual, kResidualTolerance);
  EXPECT_LT(solution.closed_loop_radius, 1.0);
}

TEST(DiscountedRiccati, AgreesWithValueIterationOnRandomSystems) {
  // Provenance: random systems n = 2 … 6, m = 1 … 3, γ = 0.9; seed 21.
  RandomEngine engine = RandomStream(21, 0);
  for (Eigen::Index n = 2; n <= 6; ++n) {
    const verify::RandomLqProblem problem = verify::DrawRandomLqProblem(
        {.state_dim = n, .action_dim = 1 + n % 3, .gamma = 0.9}, engine);
    const RiccatiSolution solution = SolveDiscountedRiccati(problem.system);
    EXPECT_LT(solution.relative_residual, kResidualTolerance) << "n = " << n;
    EXPECT_MATRICES_NEAR(solution.P, ValueIteration(problem.system), kValueIterationTolerance);
  }
}

TEST(DiscountedRiccati, OptimalGainIsAStationaryPointOfTheClosedFormCost) {
  // Provenance: the cart-pole at γ = 0.95 and 0.99; ∇_K J from DiscountedLqReference must
  // vanish at K* (an independent route: Lyapunov-based gradient vs Riccati).
  for (double gamma : {0.95, 0.99}) {
    const LinearQuadraticSystem system = CartPole(gamma);
    const RiccatiSolution solution = SolveDiscountedRiccati(system);
    const Eigen::VectorXd eta = Eigen::VectorXd::Zero(1);
    const DiscountedLqReference at_optimum(system,
                                           GaussianLinearPolicy(solution.K, eta, kPaperSigmaMin));
    const DiscountedLqReference nearby(
        system, GaussianLinearPolicy(solution.K * 1.01, eta, kPaperSigmaMin));
    EXPECT_LT(at_optimum.Gradient().head(4).norm(),
              kStationarityTolerance * nearby.Gradient().head(4).norm())
        << "gamma = " << gamma;
    EXPECT_LT(at_optimum.J(), nearby.J());
  }
}

TEST(DiscountedRiccati, IsInvariantToTheScaleOfTheInput) {
  // Provenance: an input that acts 1e8 times more strongly, u' = u/b with R' = b²R, is the
  // same problem: K*' = K*/b and P' = P. Before pencil balancing and Newton refinement,
  // B = [0; 1e8] gave a K* 4 % off with residual 0.0077 (and 0.14 here).
  Eigen::Matrix2d A;
  A << 1, 0.1, 0, 1;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const auto system = [&](double b, double r) {
    return LinearQuadraticSystem(A, Eigen::Vector2d(0, b), I, Eigen::MatrixXd::Constant(1, 1, r),
                                 0.1 * I, 0.01 * I, Eigen::Vector2d::Zero(), 0.95);
  };
  const RiccatiSolution unit = SolveDiscountedRiccati(system(1.0, 1.0));
  for (const double b : {1e-6, 1e4, 1e8}) {
    const RiccatiSolution strong = SolveDiscountedRiccati(system(b, b * b));
    EXPECT_LT(strong.relative_residual, kResidualTolerance) << "b = " << b;
    EXPECT_MATRICES_NEAR(b * strong.K, unit.K, kResidualTolerance * 1e3);
    EXPECT_MATRICES_NEAR(strong.P, unit.P, kResidualTolerance * 1e3);
  }
  // R = 1 with B = [0; 1e8] is B = [0; 1] with R = 1e-16; value iteration agrees on P.
  const RiccatiSolution strong = SolveDiscountedRiccati(system(1e8, 1.0));
  const RiccatiSolution cheap = SolveDiscountedRiccati(system(1.0, 1e-16));
  EXPECT_LT(strong.relative_residual, kResidualTolerance);
  EXPECT_MATRICES_NEAR(1e8 * strong.K, cheap.K, 1e-9);
  EXPECT_MATRICES_NEAR(strong.P, ValueIteration(system(1e8, 1.0)), kValueIterationTolerance);
}

TEST(DiscountedRiccati, SolvesSystemsAtScalesThatDefeatThePencil) {
  // Stable, stabilisable systems whose symplectic pencil the Schur method could not resolve
  // ("U1 singular", or a wrong count of stable eigenvalues): the cart-pole with A × 1e-150,
  // R × 1e150 or R × 1e-150, or γ = 5e-324, and ρ(A) = 0.9 with Q = diag(1, 2e20),
  // R = 5e-237, A₀₀ = 9e-290. Each is solved (Newton's method from a stabilising gain) to the
  // residual of the ordinary cases and agrees with value iteration.
  const LinearQuadraticSystem c = CartPole(0.95);
  const auto with = [&c](const Eigen::MatrixXd& A, const Eigen::MatrixXd& R, double gamma) {
    return LinearQuadraticSystem(A, c.B(), c.Q(), R, c.Sigma0(), c.SigmaT(), c.mu0(), gamma);
  };
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const std::vector<std::pair<std::string, LinearQuadraticSystem>> systems = {
      {"A x 1e-150", with(c.A() * 1e-150, c.R(), 0.95)},
      {"R x 1e150", with(c.A(), c.R() * 1e150, 0.95)},
      {"R x 1e-150", with(c.A(), c.R() * 1e-150, 0.95)},
      {"gamma 5e-324", with(c.A(), c.R(), 5e-324)},
      {"Q diag(1, 2e20)",
       LinearQuadraticSystem(Eigen::Matrix2d{{9e-290, 0}, {0, 0.9}}, Eigen::Vector2d(1, 1),
                             Eigen::Matrix2d{{1, 0}, {0, 2e20}},
                             Eigen::MatrixXd::Constant(1, 1, 5e-237), 0.1 * I, 0.001 * I,
                             Eigen::Vector2d::Zero(), 0.95)}};
  for (const auto& [name, system] : systems) {
    const RiccatiSolution solution = SolveDiscountedRiccati(system);
    EXPECT_LT(solution.relative_residual, kResidualTolerance) << name;
    EXPECT_LT(solution.closed_loop_radius, 1.0) << name;
    EXPECT_MATRICES_NEAR(solution.P, ValueIteration(system), kValueIterationTolerance) << name;
  }
}

TEST(DiscountedRiccati, RefusesAnUnstabilisableSystem) {
  // x₂ grows by 2 per step and no input reaches it: no stabilising solution for γ = 0.9.
  Eigen::Matrix2d A;
  A << 0.5, 0, 0, 2;
  const Eigen::Vector2d B(1, 0);
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const LinearQuadraticSystem system(A, B, I, Eigen::MatrixXd::Identity(1, 1), I, 0.01 * I,
                                     Eigen::Vector2d::Zero(), 0.9);
  {
    const std::string refusal = testing::RefusalOf([&] { SolveDiscountedRiccati(system); });
    EXPECT_NE(refusal.find("no stabilising solution"), std::string::npos) << refusal;
  }
}

}  // namespace riccati_equation_test
}  // namespace natgrad::reference
