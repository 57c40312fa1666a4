#include "natgrad/model/linear_quadratic_system.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/refusal.h"

namespace natgrad {
namespace linear_quadratic_system_test {

struct Fields {
  Eigen::MatrixXd A = Eigen::Matrix2d::Identity() * 0.5;
  Eigen::MatrixXd B = Eigen::Vector2d(0, 1);
  Eigen::MatrixXd Q = Eigen::Matrix2d::Identity();
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  Eigen::MatrixXd Sigma0 = Eigen::Matrix2d::Identity();
  Eigen::MatrixXd SigmaT = Eigen::Matrix2d::Identity() * 0.1;
  Eigen::VectorXd mu0 = Eigen::Vector2d(1, -1);
  double gamma = 0.9;

  std::string Error() const {
    return testing::RefusalOf(
        [&] { LinearQuadraticSystem(A, B, Q, R, Sigma0, SigmaT, mu0, gamma); });
  }
};

TEST(LinearQuadraticSystem, AcceptsAValidSystemAndEvaluatesTheCost) {
  const Fields f;
  const LinearQuadraticSystem s(f.A, f.B, f.Q, f.R, f.Sigma0, f.SigmaT, f.mu0, f.gamma);
  EXPECT_EQ(s.state_dim(), 2);
  EXPECT_EQ(s.action_dim(), 1);
  // c = xᵀQx + uᵀRu = (1 + 4) + 9.
  EXPECT_DOUBLE_EQ(s.Cost(Eigen::Vector2d(1, 2), Eigen::VectorXd::Constant(1, 3)), 14.0);
  EXPECT_DOUBLE_EQ(s.WithGamma(0.5).gamma(), 0.5);
}

TEST(LinearQuadraticSystem, ErrorsNameTheFieldAndTheRule) {
  Fields f;
  f.B = Eigen::Vector3d(0, 1, 0);
  EXPECT_EQ(f.Error(), "B must be 2x1, got 3x1");
  f = Fields();
  f.Q(0, 1) = 0.5;
  EXPECT_NE(f.Error().find("Q must be symmetric"), std::string::npos) << f.Error();
  f = Fields();
  f.R(0, 0) = 0.0;
  EXPECT_NE(f.Error().find("R must be positive definite"), std::string::npos) << f.Error();
  f = Fields();
  f.SigmaT(1, 1) = -1.0;
  EXPECT_NE(f.Error().find("SigmaT must be positive semi-definite"), std::string::npos);
  f = Fields();
  f.mu0 = Eigen::Vector3d::Zero();
  EXPECT_EQ(f.Error(), "mu0 must be 2x1, got 3x1");
  f = Fields();
  f.gamma = 0.0;
  EXPECT_EQ(f.Error(), "gamma must lie in (0, 1], got 0");
  f.gamma = 1.5;
  EXPECT_EQ(f.Error(), "gamma must lie in (0, 1], got 1.5");
}

}  // namespace linear_quadratic_system_test
}  // namespace natgrad
