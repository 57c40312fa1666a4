#include "natgrad/model/gaussian_linear_policy.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace gaussian_linear_policy_test {

constexpr double kDerivativeTolerance = 1e-8;   // analytic vs Richardson FD of smooth terms
constexpr double kQuadratureTolerance = 1e-10;  // 61-point Gauss–Kronrod on Gaussian moments

// Provenance: two actions, three states, η of both signs.
GaussianLinearPolicy TwoActionPolicy() {
  Eigen::MatrixXd K(2, 3);
  K << 1.0, -2.0, 0.5, 0.3, 0.0, -1.5;
  return GaussianLinearPolicy(K, Eigen::Vector2d(-0.7, 1.3), 0.1);
}

TEST(GaussianLinearPolicy, ThetaIsRowMajorGainsThenEta) {
  const GaussianLinearPolicy policy = TwoActionPolicy();
  Eigen::VectorXd expected(8);
  expected << 1.0, -2.0, 0.5, 0.3, 0.0, -1.5, -0.7, 1.3;
  EXPECT_EQ(policy.Theta(), expected);
  const GaussianLinearPolicy back = GaussianLinearPolicy::FromTheta(expected, 3, 2, 0.1);
  EXPECT_EQ(back.K(), policy.K());
  EXPECT_EQ(back.eta(), policy.eta());
}

TEST(GaussianLinearPolicy, SigmaIsTheShiftedLogisticAndStableAtExtremes) {
  const GaussianLinearPolicy extremes(Eigen::MatrixXd::Zero(3, 1), Eigen::Vector3d(-800, 0, 800),
                                      0.1);
  EXPECT_DOUBLE_EQ(extremes.Sigma()(0), 1.1);
  EXPECT_DOUBLE_EQ(extremes.Sigma()(1), 0.6);
  EXPECT_DOUBLE_EQ(extremes.Sigma()(2), 0.1);
  EXPECT_TRUE(extremes.SigmaDerivative().allFinite());
  EXPECT_DOUBLE_EQ(extremes.SigmaDerivative()(1), -0.25);
  EXPECT_TRUE(extremes.SigmaSecondDerivative().allFinite());
}

TEST(GaussianLinearPolicy, ScoreIsTheGradientOfTheLogDensity) {
  const GaussianLinearPolicy policy = TwoActionPolicy();
  const Eigen::Vector3d x(0.4, -1.0, 2.0);
  const Eigen::Vector2d u(1.0, -0.5);
  const auto fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return GaussianLinearPolicy::FromTheta(theta, 3, 2, 0.1).LogDensity(x, u);
      },
      policy.Theta());
  EXPECT_MATRICES_NEAR(policy.Score(x, u), fd.gradient, kDerivativeTolerance);
}

TEST(GaussianLinearPolicy, ScoreHessianIsTheJacobianOfTheScore) {
  const GaussianLinearPolicy policy = TwoActionPolicy();
  const Eigen::Vector3d x(0.4, -1.0, 2.0);
  const Eigen::Vector2d u(1.0, -0.5);
  const Eigen::MatrixXd H = policy.ScoreHessian(x, u);
  for (Eigen::Index k = 0; k < policy.ParameterCount(); ++k) {
    const auto fd = verify::RichardsonDifferentiate(
        [&](const Eigen::VectorXd& theta) {
          return GaussianLinearPolicy::FromTheta(theta, 3, 2, 0.1).Score(x, u)(k);
        },
        policy.Theta());
    EXPECT_MATRICES_NEAR(H.row(k).transpose(), fd.gradient, kDerivativeTolerance) << "row " << k;
  }
  EXPECT_MATRICES_NEAR(H, H.transpose(), 1e-15);
}

TEST(GaussianLinearPolicy, PointFisherIsTheActionIntegralOfScoreOuterProducts) {
  // Eq. 19 for one action: ∫ π(u|x) ∇log π ∇log πᵀ du and −∫ π ∇² log π du by adaptive
  // Gauss–Kronrod quadrature over u ∈ (−∞, ∞), against the closed form.
  const GaussianLinearPolicy policy(Eigen::RowVector2d(0.8, -0.3),
                                    Eigen::VectorXd::Constant(1, 0.4), 0.1);
  const Eigen::Vector2d x(1.5, -0.7);
  const Eigen::MatrixXd closed_form = policy.PointFisher(x);
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index a = 0; a < 3; ++a) {
    for (Eigen::Index b = 0; b < 3; ++b) {
      const auto integrate = [&](auto integrand) {
        return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, -inf, inf,
                                                                             15, 1e-13);
      };
      const double outer = integrate([&](double u) {
        const Eigen::VectorXd action = Eigen::VectorXd::Constant(1, u);
        const Eigen::VectorXd s = policy.Score(x, action);
        return std::exp(policy.LogDensity(x, action)) * s(a) * s(b);
      });
      const double hessian = integrate([&](double u) {
        const Eigen::VectorXd action = Eigen::VectorXd::Constant(1, u);
        return -std::exp(policy.LogDensity(x, action)) * policy.ScoreHessian(x, action)(a, b);
      });
      EXPECT_NEAR(outer, closed_form(a, b), kQuadratureTolerance) << a << "," << b;
      EXPECT_NEAR(hessian, closed_form(a, b), kQuadratureTolerance) << a << "," << b;
    }
  }
}

TEST(GaussianLinearPolicy, RefusesBadParameters) {
  EXPECT_THROW(GaussianLinearPolicy(Eigen::RowVector2d(1, 2), Eigen::Vector2d(0, 0), 0.1),
               std::invalid_argument);
  EXPECT_THROW(GaussianLinearPolicy(Eigen::RowVector2d(1, 2), Eigen::VectorXd::Zero(1), 0.0),
               std::invalid_argument);
  {
    const std::string refusal = testing::RefusalOf(
        [&] { GaussianLinearPolicy::FromTheta(Eigen::Vector3d(1, 2, 3), 4, 1, 0.1); });
    EXPECT_NE(refusal.find("must have length 5, got 3"), std::string::npos);
  }
  // m·n + m = 4·2⁶² + 4 wraps round to 4: the four entries must not pass for 2⁶² gains a row.
  const Eigen::Index wraps = Eigen::Index{1} << 62;
  EXPECT_NE(testing::RefusalOf([&] {
              GaussianLinearPolicy::FromTheta(Eigen::Vector4d::Zero(), wraps, 4, 0.1);
            }).find("is not a size"),
            std::string::npos);
  EXPECT_EQ(testing::RefusalOf(
                [&] { GaussianLinearPolicy::FromTheta(Eigen::VectorXd::Zero(0), -1, -1, 0.1); }),
            "state_dim n must be >= 1, got -1");
}

}  // namespace gaussian_linear_policy_test
}  // namespace natgrad
