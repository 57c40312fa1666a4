#include "natgrad/math/stein_equation.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/kronecker_stein.h"
#include "natgrad/verify/random_lq_problem.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace stein_equation_test {

// Round-off: a backward-stable O(n³) solve leaves a relative residual of a few n·ε; 1e-12
// leaves room for n = 60 and ρ(F) = 0.95.
constexpr double kResidualTolerance = 1e-12;
// Agreement with the Kronecker oracle: both solve the same well-conditioned system
// (1/(1 − ρ²) ≤ 10), so they agree to about κ·ε.
constexpr double kOracleTolerance = 1e-11;

Eigen::MatrixXd RandomMatrixWithRadius(Eigen::Index n, double radius, RandomEngine& engine) {
  Eigen::MatrixXd F = StandardNormalVector(n * n, engine).reshaped(n, n);
  return F * (radius / SpectralRadius(F));
}

TEST(SteinEquation, AgreesWithKroneckerOracleOnSmallSystems) {
  // Provenance: random F of n = 1 … 6 scaled to ρ = 0.95, random SPD C; seed 11.
  RandomEngine engine = RandomStream(11, 0);
  for (Eigen::Index n = 1; n <= 6; ++n) {
    const Eigen::MatrixXd F = RandomMatrixWithRadius(n, 0.95, engine);
    const Eigen::MatrixXd C = verify::RandomSpd(n, engine);
    const SteinSolution solution = SolveStein(F, C);
    EXPECT_MATRICES_NEAR(solution.X, verify::KroneckerStein(F, C), kOracleTolerance);
    EXPECT_LT(solution.relative_residual, kResidualTolerance) << "n = " << n;
    EXPECT_NEAR(solution.spectral_radius, 0.95, 1e-12);
  }
}

TEST(SteinEquation, HandlesComplexEigenvaluePairs) {
  // Provenance: a rotation by 1 rad scaled to 0.9 (one 2×2 Schur block) beside a real
  // eigenvalue −0.5, conjugated by a fixed non-orthogonal basis.
  Eigen::Matrix3d D;
  D << 0.9 * std::cos(1.0), -0.9 * std::sin(1.0), 0, 0.9 * std::sin(1.0), 0.9 * std::cos(1.0), 0, 0,
      0, -0.5;
  Eigen::Matrix3d V;
  V << 1, 2, 0, 0, 1, 3, 1, 0, 1;
  const Eigen::MatrixXd F = V * D * V.inverse();
  const Eigen::MatrixXd C = Eigen::Vector3d(1, 2, 3).asDiagonal();
  const SteinSolution solution = SolveStein(F, C);
  EXPECT_MATRICES_NEAR(solution.X, verify::KroneckerStein(F, C), kOracleTolerance);
  EXPECT_LT(solution.relative_residual, kResidualTolerance);
}

TEST(SteinEquation, ResidualIsRoundOffForLargeSystems) {
  // Provenance: n = 60 (the paper's 30-DOF humanoid state), ρ = 0.95; seed 12.
  RandomEngine engine = RandomStream(12, 0);
  const Eigen::MatrixXd F = RandomMatrixWithRadius(60, 0.95, engine);
  const SteinSolution solution = SolveStein(F, verify::RandomSpd(60, engine));
  EXPECT_LT(solution.relative_residual, kResidualTolerance);
}

TEST(SteinEquation, RefusesSpectralRadiusAtLeastOneNamingIt) {
  const Eigen::MatrixXd F = Eigen::Vector2d(1.5, 0.2).asDiagonal();
  {
    const std::string refusal =
        testing::RefusalOf([&] { SolveStein(F, Eigen::MatrixXd::Identity(2, 2)); });
    EXPECT_NE(refusal.find("ρ(F) = 1.5"), std::string::npos) << refusal;
  }
}

TEST(SteinEquation, RefusesNonSymmetricRightHandSide) {
  Eigen::Matrix2d C;
  C << 1, 2, 0, 1;
  EXPECT_THROW(SolveStein(0.5 * Eigen::MatrixXd::Identity(2, 2), C), std::invalid_argument);
}

}  // namespace stein_equation_test
}  // namespace natgrad::reference
