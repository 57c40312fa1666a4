#include "natgrad/math/fisher_solve.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace fisher_solve_test {

constexpr double kRoundOff = 1e-14;  // a 2×2 LDLT solve of a well-conditioned matrix

std::string ErrorOf(const Eigen::MatrixXd& F, const Eigen::VectorXd& g) {
  return testing::RefusalOf([&] { SolveFisherSystem(F, g, "test"); });
}

TEST(SolveFisherSystem, IsExactUnderAScaleOfFAndGTogether) {
  // F⁻¹g is invariant to (F, g) → (cF, cg); Eigen's LDLT alone returns 0 once the pivots are
  // below DBL_MIN (c = 1e-300 here puts them at ~1e-300, normal; 1e-307 near the edge).
  const Eigen::Matrix2d F = (Eigen::Matrix2d() << 2, 1, 1, 3).finished();
  const Eigen::Vector2d g(1, -1);
  const Eigen::VectorXd unit = SolveFisherSystem(F, g, "test");
  EXPECT_MATRICES_NEAR(F * unit, Eigen::MatrixXd(g), kRoundOff);
  for (const double c : {1e-290, 1e-200, 1e-20, 1e20, 1e200, 1e300}) {
    EXPECT_MATRICES_NEAR(SolveFisherSystem(c * F, c * g, "test"), unit, kRoundOff);
  }
}

TEST(SolveFisherSystem, RefusesAnUnderflowedOrSingularFisherMatrix) {
  // Provenance: the two-state MDP of docs/examples at θ = (1e300, −1e300) has F ≈ diag(6.8e-310,
  // 4.9e-309), subnormal, for which the earlier solve printed a natural gradient of 0.
  const Eigen::Matrix2d subnormal = Eigen::Vector2d(6.8e-310, 4.9e-309).asDiagonal();
  EXPECT_EQ(
      ErrorOf(subnormal, Eigen::Vector2d(-2e-308, 2.5e-307))
          .find("test: the Fisher matrix has underflowed (largest entry 4.9e-309 < 1.00208e-292)"),
      0u);
  EXPECT_EQ(ErrorOf(Eigen::Matrix2d::Zero(), Eigen::Vector2d(1, 1))
                .find("test: the Fisher matrix "
                      "has underflowed"),
            0u);
  const Eigen::Matrix2d singular = (Eigen::Matrix2d() << 1, 1, 1, 1).finished();
  EXPECT_EQ(ErrorOf(singular, Eigen::Vector2d(1, 1)).find("test: the Fisher matrix is singular"),
            0u);
  EXPECT_EQ(ErrorOf(1e-250 * singular, Eigen::Vector2d(1, 1))
                .find("test: the Fisher matrix is "
                      "singular"),
            0u);
}

}  // namespace fisher_solve_test
}  // namespace natgrad::reference
