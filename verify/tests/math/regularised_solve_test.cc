#include "natgrad/math/regularised_solve.h"

#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/matrix_expect.h"

namespace natgrad {
namespace regularised_solve_test {

TEST(RegularisedSolve, SolvesAWellConditionedSystemExactly) {
  Eigen::Matrix3d A;
  A << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d x(1, -2, 3);
  const RegularisedSolution s = RegularisedSolve(A, A * x);
  EXPECT_MATRICES_NEAR(s.x, x, 1e-14);
  EXPECT_EQ(s.regularisation, 0.0);
  EXPECT_LT(s.condition_number, 10.0);
}

TEST(RegularisedSolve, RegularisesASingularSystemAndSaysSo) {
  // Rank one: the minimum-norm-like Tikhonov solution, finite, with λ reported.
  const Eigen::Matrix2d A = Eigen::Vector2d(1, 1) * Eigen::RowVector2d(1, 1);
  const RegularisedSolution s = RegularisedSolve(A, Eigen::Vector2d(2, 2));
  EXPECT_TRUE(s.x.allFinite());
  EXPECT_GT(s.regularisation, 0.0);
  EXPECT_GT(s.condition_number, kMaxCondition);
  EXPECT_MATRICES_NEAR(s.x, Eigen::Vector2d(1, 1), 1e-6);
}

TEST(RegularisedSolve, SolvesLeastSquaresForTallSystems) {
  Eigen::MatrixXd A(3, 2);
  A << 1, 0, 0, 1, 1, 1;
  const RegularisedSolution s = RegularisedSolve(A, Eigen::Vector3d(1, 1, 3));
  // Normal equations: [2 1; 1 2] x = [4; 4] → x = [4/3, 4/3].
  EXPECT_MATRICES_NEAR(s.x, Eigen::Vector2d(4.0 / 3, 4.0 / 3), 1e-14);
}

TEST(RegularisedSolve, RefusesBadInput) {
  EXPECT_THROW(RegularisedSolve(Eigen::MatrixXd::Identity(2, 2), Eigen::Vector3d::Zero()),
               std::invalid_argument);
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  A(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RegularisedSolve(A, Eigen::Vector2d::Zero()), std::invalid_argument);
}

}  // namespace regularised_solve_test
}  // namespace natgrad
