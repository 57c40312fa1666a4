#include "natgrad/math/matrix_checks.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/refusal.h"

namespace natgrad {
namespace {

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

}  // namespace
}  // namespace natgrad
