// The Schur Stein solver agrees with the Kronecker oracle and leaves a round-off residual on
// random stable problems.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/math/stein_equation.h"
#include "natgrad/verify/kronecker_stein.h"
#include "natgrad/verify/random_lq_problem.h"

namespace natgrad::properties {
namespace {

constexpr double kResidualTolerance = 1e-12;  // backward-stable O(n³) solve, n ≤ 6
constexpr double kOracleTolerance = 1e-10;    // κ ≤ 1/(1 − 0.99²) ≈ 50 times round-off

RC_GTEST_PROP(SteinEquation, SchurSolverAgreesWithKroneckerOracle, ()) {
  const int n = *rc::gen::inRange(1, 7);
  const double radius = *rc::gen::element(0.1, 0.5, 0.9, 0.99);
  RandomEngine engine = RandomStream(*rc::gen::arbitrary<std::uint64_t>(), 0);
  Eigen::MatrixXd F = StandardNormalVector(n * n, engine).reshaped(n, n);
  F *= radius / SpectralRadius(F);
  const Eigen::MatrixXd C = verify::RandomSpd(n, engine);
  const SteinSolution solution = SolveStein(F, C);
  const Eigen::MatrixXd oracle = verify::KroneckerStein(F, C);
  RC_ASSERT(solution.relative_residual <= kResidualTolerance);
  RC_ASSERT((solution.X - oracle).norm() <= kOracleTolerance * oracle.norm());
}

}  // namespace
}  // namespace natgrad::properties
