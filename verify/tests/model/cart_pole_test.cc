#include "natgrad/model/cart_pole.h"

#include <numbers>

#include <gtest/gtest.h>

namespace natgrad {
namespace cart_pole_test {

TEST(CartPole, MatchesSection41) {
  // Provenance: section 4.1 of the paper, entry by entry.
  const LinearQuadraticSystem s = CartPole();
  const double tau = 1.0 / 60.0;
  EXPECT_DOUBLE_EQ(s.A()(0, 1), tau);
  EXPECT_DOUBLE_EQ(s.A()(2, 3), tau);
  EXPECT_DOUBLE_EQ(s.A()(3, 2), 13.2 * tau);
  EXPECT_DOUBLE_EQ(s.A().diagonal().sum(), 4.0);
  EXPECT_DOUBLE_EQ(s.A().sum(), 4.0 + 2 * tau + 13.2 * tau);
  EXPECT_DOUBLE_EQ(s.B()(1, 0), tau);
  EXPECT_DOUBLE_EQ(s.B()(3, 0), 13.2 * tau / 9.81);
  EXPECT_DOUBLE_EQ(s.B().sum(), tau + 13.2 * tau / 9.81);
  EXPECT_EQ(s.Q().diagonal(), Eigen::Vector4d(1.25, 1, 12, 0.25));
  EXPECT_DOUBLE_EQ(s.R()(0, 0), 0.01);
  EXPECT_EQ(s.Sigma0().diagonal(), Eigen::Vector4d::Constant(0.1));
  EXPECT_EQ(s.SigmaT().diagonal(), Eigen::Vector4d::Constant(0.001));
  EXPECT_EQ(s.mu0(), Eigen::Vector4d::Zero());
  EXPECT_DOUBLE_EQ(s.gamma(), 0.95);
}

TEST(CartPole, CentrePolicyIsTheMiddleOfThePapersInitialPolicies) {
  // Provenance: K from [10 ± 400, 15 ± 400, −90 ± 400, −25 ± 400], σ from 0.5 ± 0.4 … the
  // default takes the K centre and η = 0, i.e. σ = 0.1 + 0.5.
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  EXPECT_EQ(policy.Theta(), (Eigen::VectorXd(5) << 10, 15, -90, -25, 0).finished());
  EXPECT_DOUBLE_EQ(policy.Sigma()(0), 0.6);
}

TEST(CartPole, AcceptableRegionIsSixtyDegreesAndThreeMetresWide) {
  const CartPoleAcceptableRegion region;
  EXPECT_TRUE(region.Contains(Eigen::Vector4d(1.5, 10, std::numbers::pi / 6, -10)));
  EXPECT_FALSE(region.Contains(Eigen::Vector4d(1.51, 0, 0, 0)));
  EXPECT_FALSE(region.Contains(Eigen::Vector4d(0, 0, -0.53, 0)));  // 0.53 > π/6 = 0.5236
}

}  // namespace cart_pole_test
}  // namespace natgrad
