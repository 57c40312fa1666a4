#include "natgrad/math/matrix_checks.h"

#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/refusal.h"

namespace natgrad {
namespace matrix_checks_test {

std::string MessageOf(void (*check)(const std::string&, const Eigen::MatrixXd&),
                      const Eigen::MatrixXd& M) {
  return testing::RefusalOf([&] { check("Q", M); });
}

TEST(MatrixChecks, NameTheFieldAndTheRule) {
  Eigen::Matrix2d asymmetric;
  asymmetric << 1, 2, 0, 1;
  EXPECT_EQ(MessageOf(&RequireSymmetric, asymmetric), "Q must be symmetric (got [1, 2; 0, 1])");
  const Eigen::Matrix2d indefinite = Eigen::Vector2d(1, -1).asDiagonal();
  EXPECT_NE(MessageOf(&RequirePositiveSemidefinite, indefinite)
                .find("Q must be positive semi-definite, smallest eigenvalue -1"),
            std::string::npos);
  const Eigen::Matrix2d singular = Eigen::Vector2d(1, 0).asDiagonal();
  EXPECT_EQ(MessageOf(&RequirePositiveSemidefinite, singular), "");
  EXPECT_NE(MessageOf(&RequirePositiveDefinite, singular).find("must be positive definite"),
            std::string::npos);
  Eigen::Matrix2d not_finite = Eigen::Matrix2d::Identity();
  not_finite(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(MessageOf(&RequireFinite, not_finite).find("must have finite entries"),
            std::string::npos);
}

TEST(MatrixChecks, DefinitenessIsJudgedRelativeToTheMatrixsOwnScale) {
  // A matrix and its multiples pass or fail together, over 48 decades.
  const Eigen::Matrix2d spd = (Eigen::Matrix2d() << 2, 1, 1, 2).finished();
  const Eigen::Matrix2d near_singular = Eigen::Vector2d(1, 1e-13).asDiagonal();
  for (const double scale : {1e-24, 1e-14, 1e-10, 1.0, 1e10, 1e24}) {
    EXPECT_EQ(MessageOf(&RequirePositiveDefinite, scale * spd), "") << scale;
    EXPECT_EQ(MessageOf(&RequirePositiveSemidefinite, scale * spd), "") << scale;
    EXPECT_NE(MessageOf(&RequirePositiveDefinite, scale * near_singular), "") << scale;
    EXPECT_NE(MessageOf(&RequireSymmetric, scale * (Eigen::Matrix2d() << 1, 1e-6, 0, 1).finished()),
              "")
        << scale;
  }
  EXPECT_NE(MessageOf(&RequirePositiveDefinite, Eigen::Matrix2d::Zero()), "");
  EXPECT_EQ(MessageOf(&RequirePositiveSemidefinite, Eigen::Matrix2d::Zero()), "");
}

TEST(MatrixChecks, ShapeMessageGivesBothShapes) {
  EXPECT_EQ(testing::RefusalOf([&] { RequireShape("B", Eigen::MatrixXd::Zero(3, 1), 4, 1); }),
            "B must be 4x1, got 3x1");
}

TEST(MatrixChecks, SizesThatWouldWrapRoundAreRefusedNotMatched) {
  EXPECT_EQ(CheckedSize("rows S·A", 3, 4), 12);
  EXPECT_EQ(CheckedSize("m·n + m", 2, 3, 2), 8);
  // 2⁶²·4 is 0 modulo 2⁶⁴: unchecked, S = 2⁶² + 1 states of 4 actions would pass for 4 rows.
  const Eigen::Index huge = (Eigen::Index{1} << 62) + 1;
  EXPECT_EQ(testing::RefusalOf([&] { CheckedSize("rows S·A", huge, 4); }),
            "rows S·A = 4611686018427387905·4 is not a size (negative, or past "
            "9223372036854775807)");
  const Eigen::Index largest = std::numeric_limits<Eigen::Index>::max();
  EXPECT_NE(testing::RefusalOf([&] { CheckedSize("m·n + m", 1, largest, 1); }), "");
  EXPECT_NE(testing::RefusalOf([&] { CheckedSize("rows S·A", -1, -4); }), "");
  EXPECT_EQ(testing::RefusalOf([&] { RequireCount("states S", 0); }),
            "states S must be >= 1, got 0");
  EXPECT_EQ(testing::RefusalOf([&] { RequireCount("horizon", -1, 0); }),
            "horizon must be >= 0, got -1");
}

}  // namespace matrix_checks_test
}  // namespace natgrad
