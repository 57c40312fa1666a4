#include "natgrad/model/parameterised_gaussian_policy.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace parameterised_gaussian_policy_test {

constexpr double kDerivativeTolerance = 1e-8;  // analytic vs Richardson FD of smooth terms
constexpr double kRoundOff = 1e-13;            // two routes through the same closed form

// Provenance: two actions, three states; every covariance map at a θ whose covariance part
// has both signs (a correlated Σ for kCholesky).
const std::vector<CovarianceParameters> kEveryMap{
    CovarianceParameters::kFixed,       CovarianceParameters::kStd,
    CovarianceParameters::kLogStd,      CovarianceParameters::kSoftplusStd,
    CovarianceParameters::kLogisticStd, CovarianceParameters::kCholesky};

GaussianParameterisation TwoActionMap(CovarianceParameters kind) {
  Eigen::Matrix2d fixed;
  fixed << 0.5, 0.1, 0.1, 0.3;
  return {3, 2, kind, fixed, 0.1};
}

Eigen::VectorXd TwoActionTheta(const GaussianParameterisation& map) {
  Eigen::VectorXd theta(map.ParameterCount());
  theta.head(6) << 1.0, -2.0, 0.5, 0.3, 0.0, -1.5;
  const Eigen::Vector3d covariance_part(0.8, -0.4, 0.6);
  theta.tail(map.ParameterCount() - 6) = covariance_part.head(map.ParameterCount() - 6);
  return theta;
}

class PolicyInEveryMap : public ::testing::TestWithParam<CovarianceParameters> {};

INSTANTIATE_TEST_SUITE_P(Covariance, PolicyInEveryMap, ::testing::ValuesIn(kEveryMap),
                         [](const auto& info) { return CovarianceParametersName(info.param); });

TEST_P(PolicyInEveryMap, ScoreIsTheGradientOfTheLogDensity) {
  const GaussianParameterisation map = TwoActionMap(GetParam());
  const Eigen::VectorXd theta = TwoActionTheta(map);
  const Eigen::Vector3d x(0.4, -1.0, 2.0);
  const Eigen::Vector2d u(1.0, -0.5);
  const auto fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& t) { return map.At(t).LogDensity(x, u); }, theta);
  EXPECT_MATRICES_NEAR(map.At(theta).Score(x, u), fd.gradient, kDerivativeTolerance);
}

TEST_P(PolicyInEveryMap, ChainGradientIsTheGradientOfALinearFunctionOfKAndSigma) {
  // f(θ) = tr(G_Kᵀ K(θ)) + tr(G_Σ Σ(θ)) has ∇f = ChainGradient(G_K, G_Σ) for any G_K and a
  // symmetric G_Σ: the chain rule every reference applies, against finite differences.
  const GaussianParameterisation map = TwoActionMap(GetParam());
  const Eigen::VectorXd theta = TwoActionTheta(map);
  Eigen::MatrixXd G_K(2, 3), G_Sigma(2, 2);
  G_K << 0.7, -1.1, 0.2, 1.9, 0.4, -0.6;
  G_Sigma << 1.3, -0.45, -0.45, 0.8;
  const auto fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& t) {
        const ParameterisedGaussianPolicy p = map.At(t);
        return G_K.cwiseProduct(p.K()).sum() + G_Sigma.cwiseProduct(p.Covariance()).sum();
      },
      theta);
  EXPECT_MATRICES_NEAR(map.At(theta).ChainGradient(G_K, G_Sigma), fd.gradient,
                       kDerivativeTolerance);
}

TEST_P(PolicyInEveryMap, PointFisherIsTheActionIntegralOfScoreOuterProducts) {
  // Eq. 19: E_u[∇log π ∇log πᵀ] over u = Kx + Lz, z ~ N(0, I₂). The score is a polynomial of
  // degree 2 in z, the outer product of degree 4: the 3-point Gauss–Hermite rule of N(0, 1)
  // (nodes 0, ±√3, weights 2/3, 1/6, 1/6; exact to degree 5) in each coordinate integrates it
  // exactly, so only round-off separates it from StateMomentFisher(xxᵀ, 1).
  const GaussianParameterisation map = TwoActionMap(GetParam());
  const ParameterisedGaussianPolicy policy = map.At(TwoActionTheta(map));
  const Eigen::Vector3d x(1.5, -0.7, 0.2);
  const Eigen::MatrixXd L = policy.CovarianceFactor();
  const Eigen::Vector3d nodes(0.0, std::sqrt(3.0), -std::sqrt(3.0));
  const Eigen::Vector3d weights(2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0);
  Eigen::MatrixXd quadrature =
      Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::VectorXd s =
          policy.Score(x, policy.Mean(x) + L * Eigen::Vector2d(nodes(i), nodes(j)));
      quadrature += weights(i) * weights(j) * s * s.transpose();
    }
  }
  const Eigen::MatrixXd closed_form = policy.StateMomentFisher(x * x.transpose(), 1.0);
  EXPECT_MATRICES_NEAR(quadrature, closed_form, kRoundOff * closed_form.norm());
}

TEST(ParameterisedGaussianPolicy, NatgradsOwnPolicyIsOneParameterisation) {
  Eigen::MatrixXd K(2, 3);
  K << 1.0, -2.0, 0.5, 0.3, 0.0, -1.5;
  const GaussianLinearPolicy paper(K, Eigen::Vector2d(-0.7, 1.3), 0.1);
  const ParameterisedGaussianPolicy general = Parameterised(paper);
  const Eigen::Vector3d x(0.4, -1.0, 2.0);
  const Eigen::Vector2d u(1.0, -0.5), epsilon(0.3, -1.2);
  EXPECT_MATRICES_NEAR(general.Score(x, u), paper.Score(x, u), kRoundOff);
  EXPECT_NEAR(general.LogDensity(x, u), paper.LogDensity(x, u), kRoundOff);
  EXPECT_MATRICES_NEAR(general.Action(x, epsilon), paper.Action(x, epsilon), kRoundOff);
  const Eigen::Matrix3d M = x * x.transpose() + Eigen::Matrix3d::Identity();
  EXPECT_MATRICES_NEAR(general.StateMomentFisher(M, 2.5), paper.StateMomentFisher(M, 2.5),
                       kRoundOff);
}

TEST(ParameterisedGaussianPolicy, RestrictedKeepsTheChosenParametersInTheirGivenOrder) {
  const GaussianParameterisation map = TwoActionMap(CovarianceParameters::kCholesky);
  const ParameterisedGaussianPolicy full = map.At(TwoActionTheta(map));
  const std::vector<Eigen::Index> free{7, 0, 4};
  const ParameterisedGaussianPolicy part = full.Restricted(free);
  const Eigen::Vector3d x(0.4, -1.0, 2.0);
  const Eigen::Vector2d u(1.0, -0.5);
  const Eigen::VectorXd score = full.Score(x, u);
  const Eigen::MatrixXd F = full.StateMomentFisher(x * x.transpose(), 1.0);
  ASSERT_EQ(part.ParameterCount(), 3);
  for (std::size_t k = 0; k < free.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    EXPECT_NEAR(part.Score(x, u)(i), score(free[k]), kRoundOff);
    for (std::size_t l = 0; l < free.size(); ++l) {
      EXPECT_NEAR(part.StateMomentFisher(x * x.transpose(), 1.0)(i, static_cast<Eigen::Index>(l)),
                  F(free[k], free[l]), kRoundOff);
    }
  }
  EXPECT_EQ(testing::RefusalOf([&] {
              full.Restricted({0, 9});
            }),
            "free parameter index 9 must lie in [0, 9)");
  EXPECT_EQ(testing::RefusalOf([&] {
              full.Restricted({2, 2});
            }),
            "free parameter index 2 is given twice");
}

TEST(ParameterisedGaussianPolicy, RefusesWhatIsNotAGaussianPolicyNamingTheRule) {
  const GaussianParameterisation std_map = TwoActionMap(CovarianceParameters::kStd);
  Eigen::VectorXd theta = TwoActionTheta(std_map);
  theta(7) = 0.0;  // σ_1 = 0: a singular Σ
  EXPECT_NE(testing::RefusalOf([&] { std_map.At(theta); }).find("must be positive definite"),
            std::string::npos);
  EXPECT_EQ(testing::RefusalOf([&] { std_map.At(Eigen::VectorXd::Zero(3)); }),
            "theta must have length 8, got 3");
  const Eigen::MatrixXd K = Eigen::MatrixXd::Ones(1, 2);
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_NE(testing::RefusalOf([&] {
              ParameterisedGaussianPolicy(K, one, Eigen::MatrixXd::Zero(3, 1), {one});
            }).find("gain Jacobian"),
            std::string::npos);
  EXPECT_NE(testing::RefusalOf([&] {
              ParameterisedGaussianPolicy(K, one, Eigen::MatrixXd::Zero(2, 2), {one});
            }).find("covariance derivatives"),
            std::string::npos);
  Eigen::Matrix2d asymmetric;
  asymmetric << 1.0, 2.0, 0.0, 1.0;
  EXPECT_NE(testing::RefusalOf([&] {
              ParameterisedGaussianPolicy(Eigen::MatrixXd::Ones(2, 2), Eigen::Matrix2d::Identity(),
                                          Eigen::MatrixXd::Zero(4, 1), {asymmetric});
            }).find("dSigma/dtheta_0"),
            std::string::npos);
  EXPECT_EQ(testing::RefusalOf([] { ParseCovarianceParameters("diag"); }),
            "covariance parameterisation must be one of fixed, std, log_std, softplus_std, "
            "logistic_std, cholesky, got 'diag'");
  EXPECT_EQ(testing::RefusalOf([] {
              GaussianParameterisation{2, 1, CovarianceParameters::kLogisticStd, {}, 0.0}.At(
                  Eigen::VectorXd::Zero(3));
            }),
            "sigma_min must be finite and > 0, got 0");
}

}  // namespace parameterised_gaussian_policy_test
}  // namespace natgrad
