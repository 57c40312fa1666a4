#include "natgrad/model/matrix_checks.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace natgrad {
namespace {

std::string MessageOf(void (*check)(const std::string&, const Eigen::MatrixXd&),
                      const Eigen::MatrixXd& M) {
  try {
    check("Q", M);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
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

TEST(MatrixChecks, ShapeMessageGivesBothShapes) {
  try {
    RequireShape("B", Eigen::MatrixXd::Zero(3, 1), 4, 1);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "B must be 4x1, got 3x1");
  }
}

}  // namespace
}  // namespace natgrad
