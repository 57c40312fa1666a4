#include "natgrad/reference/finite_horizon_lq_reference.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"

namespace natgrad::reference {
namespace finite_horizon_lq_reference_test {

constexpr double kGradientTolerance = 1e-6;  // analytic vs Richardson FD: natgrad's bound
constexpr double kRoundOff = 1e-10;          // two closed-form routes, O(N·n³) flops each

void ExpectGradientMatchesRichardson(const LinearQuadraticSystem& system,
                                     const GaussianLinearPolicy& policy, int horizon) {
  const FiniteHorizonLqReference ref(system, policy, horizon);
  const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return FiniteHorizonLqReference(
                   system,
                   GaussianLinearPolicy::FromTheta(theta, policy.state_dim(), policy.action_dim(),
                                                   policy.sigma_min()),
                   horizon)
            .J();
      },
      policy.Theta());
  EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance);
}

TEST(FiniteHorizonLqReference, GradientMatchesRichardsonOnTheCartPole) {
  // Provenance: 2 s of cart-pole (N = 120) at γ = 1 and γ = 0.95.
  for (double gamma : {1.0, 0.95}) {
    ExpectGradientMatchesRichardson(CartPole(gamma), CartPoleCentrePolicy(), 120);
  }
}

TEST(FiniteHorizonLqReference, GradientMatchesRichardsonOnRandomSystems) {
  // Provenance: n ∈ {2, 4}, m ∈ {1, 3}, γ ∈ {0.7, 0.99}, N ∈ {0, 1, 25}, μ_0 ≠ 0; seed 41.
  RandomEngine engine = RandomStream(41, 0);
  for (Eigen::Index n : {2, 4}) {
    for (Eigen::Index m : {1, 3}) {
      for (double gamma : {0.7, 0.99}) {
        const verify::RandomLqProblem p =
            verify::DrawRandomLqProblem({.state_dim = n, .action_dim = m, .gamma = gamma}, engine);
        for (int horizon : {0, 1, 25}) {
          SCOPED_TRACE(::testing::Message()
                       << "n=" << n << " m=" << m << " gamma=" << gamma << " N=" << horizon);
          ExpectGradientMatchesRichardson(p.system, p.policy, horizon);
        }
      }
    }
  }
}

TEST(FiniteHorizonLqReference, ForwardCostAgreesWithCostToGo) {
  // J_N by the forward moment sum and by tr(P_0 X_0) + c_0 from the backward recursion.
  const LinearQuadraticSystem system = CartPole(0.98);
  const FiniteHorizonLqReference ref(system, CartPoleCentrePolicy(), 300);
  const double backward =
      ref.P0().cwiseProduct(system.Sigma0() + system.mu0() * system.mu0().transpose()).sum() +
      ref.value_constant0();
  EXPECT_NEAR(ref.J(), backward, kRoundOff * ref.J());
}

TEST(FiniteHorizonLqReference, HorizonZeroIsOneExpectedCost) {
  // J_0 = E[c_0] = tr((Q + KᵀRK)Σ_0) + R σ² with μ_0 = 0.
  const LinearQuadraticSystem system = CartPole();
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Eigen::MatrixXd K = policy.K();
  const double sigma = policy.Sigma()(0);
  const double expected =
      ((system.Q() + K.transpose() * system.R() * K) * system.Sigma0()).trace() +
      system.R()(0, 0) * sigma * sigma;
  EXPECT_NEAR(FiniteHorizonLqReference(system, policy, 0).J(), expected, kRoundOff * expected);
}

TEST(FiniteHorizonLqReference, LongHorizonConvergesToTheDiscountedReference) {
  // With γ = 0.95 the tail beyond N = 2000 is below γ^2000·J ≈ 1e-45 J: the finite horizon
  // must reproduce the infinite-horizon J and ∇J. (The summed Fisher weighs steps equally,
  // unlike d^π, so it has no infinite-horizon counterpart to compare with.)
  const LinearQuadraticSystem system = CartPole();
  const FiniteHorizonLqReference finite(system, CartPoleCentrePolicy(), 2000);
  const DiscountedLqReference infinite(system, CartPoleCentrePolicy());
  EXPECT_NEAR(finite.J(), infinite.J(), kRoundOff * infinite.J());
  EXPECT_MATRICES_NEAR(finite.Gradient(), infinite.Gradient(), kRoundOff);
}

TEST(FiniteHorizonLqReference, SummedFisherIsTheSumOfPointFishers) {
  // F_N = Σ_t E[F(θ, x_t)]; with μ_0 = 0 each x_t is N(0, X_t), and F(θ, x) is quadratic in
  // x, so E[F(θ, x_t)] = F evaluated on X_t: summing over t gives blocks Σ_t X_t/σ².
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const FiniteHorizonLqReference ref(CartPole(), policy, 10);
  const double sigma = policy.Sigma()(0);
  EXPECT_MATRICES_NEAR(ref.Fisher().topLeftCorner(4, 4), ref.SummedStateMoment() / (sigma * sigma),
                       kRoundOff);
  const double ratio = policy.SigmaDerivative()(0) / sigma;
  EXPECT_NEAR(ref.Fisher()(4, 4), 11 * 2 * ratio * ratio, kRoundOff);
  EXPECT_MATRICES_NEAR(ref.Fisher() * ref.NaturalGradient(), ref.Gradient(), kRoundOff);
}

TEST(FiniteHorizonLqReference, CheckpointedMomentsGiveTheSameBits) {
  // Provenance: the cart-pole at γ = 0.99, centre policy, N ∈ {0, 1, 15, 16, 17, 120}
  // (segment boundaries of L = ⌈√(N+1)⌉ around 16); a zero memory budget forces checkpoints.
  const LinearQuadraticSystem system = CartPole(0.99);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  for (const int horizon : {0, 1, 15, 16, 17, 120}) {
    const FiniteHorizonLqReference kept(system, policy, horizon);
    const FiniteHorizonLqReference recomputed(system, policy, horizon, 0.0);
    EXPECT_EQ(recomputed.J(), kept.J()) << horizon;
    EXPECT_EQ(recomputed.Gradient(), kept.Gradient()) << horizon;
    EXPECT_EQ(recomputed.Fisher(), kept.Fisher()) << horizon;
    EXPECT_EQ(recomputed.EpisodicNacGradient(), kept.EpisodicNacGradient()) << horizon;
    EXPECT_EQ(recomputed.P0(), kept.P0()) << horizon;
  }
}

TEST(FiniteHorizonLqReference, RefusesANegativeHorizon) {
  EXPECT_THROW(FiniteHorizonLqReference(CartPole(), CartPoleCentrePolicy(), -1),
               std::invalid_argument);
}

}  // namespace finite_horizon_lq_reference_test
}  // namespace natgrad::reference
