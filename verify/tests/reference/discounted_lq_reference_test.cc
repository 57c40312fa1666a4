#include "natgrad/reference/discounted_lq_reference.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/lq_quantities.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace discounted_lq_reference_test {

// natgrad's bound for analytic vs Richardson-extrapolated finite differences.
constexpr double kGradientTolerance = 1e-6;
// Two closed-form routes to the same number differ only by round-off of O(n³) solves.
constexpr double kRoundOff = 1e-10;

double ClosedFormJ(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                   const Eigen::VectorXd& theta) {
  return DiscountedLqReference(
             system, GaussianLinearPolicy::FromTheta(theta, policy.state_dim(), policy.action_dim(),
                                                     policy.sigma_min()))
      .J();
}

void ExpectGradientMatchesRichardson(const LinearQuadraticSystem& system,
                                     const GaussianLinearPolicy& policy) {
  const DiscountedLqReference ref(system, policy);
  const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) { return ClosedFormJ(system, policy, theta); },
      policy.Theta());
  EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance);
}

TEST(DiscountedLqReference, GradientMatchesRichardsonOnTheCartPole) {
  for (double gamma : {0.95, 0.99})
    ExpectGradientMatchesRichardson(CartPole(gamma), CartPoleCentrePolicy());
}

TEST(DiscountedLqReference, GradientMatchesRichardsonOnRandomSystems) {
  // Provenance: n ∈ {1, 3, 5}, m ∈ {1, 2}, γ ∈ {0.5, 0.9, 0.99}, μ_0 ~ N(0, I); seed 31.
  RandomEngine engine = RandomStream(31, 0);
  for (Eigen::Index n : {1, 3, 5}) {
    for (Eigen::Index m : {1, 2}) {
      for (double gamma : {0.5, 0.9, 0.99}) {
        const verify::RandomLqProblem p =
            verify::DrawRandomLqProblem({.state_dim = n, .action_dim = m, .gamma = gamma}, engine);
        SCOPED_TRACE(::testing::Message() << "n=" << n << " m=" << m << " gamma=" << gamma);
        ASSERT_GT(p.system.mu0().norm(), 0.0);
        ExpectGradientMatchesRichardson(p.system, p.policy);
      }
    }
  }
}

TEST(DiscountedLqReference, CostAgreesWithTheDiscountedStateMomentRoute) {
  // J = tr(P M_0) + c (value route) = tr((Q + KᵀRK) S) + tr(RΣ_σ)/(1 − γ) (moment route).
  const LinearQuadraticSystem system = CartPole();
  const DiscountedLqReference ref(system, CartPoleCentrePolicy());
  const ClosedLoop& loop = ref.closed_loop();
  const double gamma = system.gamma();
  const double moment_route =
      loop.stage_cost.cwiseProduct(ref.StateSecondMoment()).sum() / (1.0 - gamma) +
      loop.exploration_cost / (1.0 - gamma);
  EXPECT_NEAR(ref.J(), moment_route, kRoundOff * ref.J());
  EXPECT_LT(ref.value_residual(), 1e-13);
  EXPECT_LT(ref.moment_residual(), 1e-13);
}

TEST(DiscountedLqReference, ValueIsTheActionAverageOfQ) {
  // Eq. 4, V(x) = E_u[Q(x, u)]: Q is quadratic in u, so the two sigma points Kx ± σ
  // integrate it exactly against N(Kx, σ²).
  const DiscountedLqReference ref(CartPole(), CartPoleCentrePolicy());
  const Eigen::Vector4d x(0.3, -0.2, 0.1, 0.4);
  const Eigen::VectorXd mean = CartPoleCentrePolicy().Mean(x);
  const Eigen::VectorXd spread = CartPoleCentrePolicy().Sigma();
  const double average = 0.5 * (ref.Q(x, mean + spread) + ref.Q(x, mean - spread));
  EXPECT_NEAR(ref.V(x), average, kRoundOff * std::abs(ref.V(x)));
}

TEST(DiscountedLqReference, CompatibleFunctionRepresentsTheAdvantageExactly) {
  // Eq. 13–17 with one action: A^π(x, u) = ∇log π(u|x)ᵀ w with w = (1−γ)F⁻¹∇J.
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const DiscountedLqReference ref(CartPole(), policy);
  const Eigen::VectorXd w = ref.CompatibleWeights();
  for (const double u : {-3.0, 0.5, 7.0}) {
    const Eigen::Vector4d x(0.1 * u, 0.2, -0.3, 0.05 * u);
    const Eigen::VectorXd action = Eigen::VectorXd::Constant(1, u);
    EXPECT_NEAR(ref.A(x, action), policy.Score(x, action).dot(w),
                kRoundOff * std::max(1.0, std::abs(ref.A(x, action))))
        << "u = " << u;
  }
}

TEST(DiscountedLqReference, NaturalGradientSolvesTheFisherSystem) {
  // F · (F⁻¹∇J) = ∇J, and the gain part has the closed form 2 diag(σ²)(RK + γBᵀPA_K)/(1−γ).
  RandomEngine engine = RandomStream(32, 0);
  const verify::RandomLqProblem p =
      verify::DrawRandomLqProblem({.state_dim = 4, .action_dim = 2, .gamma = 0.9}, engine);
  const DiscountedLqReference ref(p.system, p.policy);
  const Eigen::VectorXd natural = ref.NaturalGradient();
  EXPECT_MATRICES_NEAR(ref.Fisher() * natural, ref.Gradient(), kRoundOff);
  const Eigen::MatrixXd gain_part =
      p.policy.Sigma().cwiseAbs2().asDiagonal() *
      GainSensitivity(p.system, p.policy.K(), ref.closed_loop(), ref.P()) / (1.0 - 0.9);
  EXPECT_MATRICES_NEAR(natural.head(8), gain_part.reshaped<Eigen::RowMajor>(), kRoundOff);
  EXPECT_MATRICES_NEAR(ref.CompatibleWeights(), 0.1 * natural, kRoundOff);
  // The natural and the vanilla gradient are never more than 90° apart (section 2.2).
  EXPECT_GT(natural.dot(ref.Gradient()), 0.0);
}

TEST(DiscountedLqReference, FisherIsTheAverageOfPointFishers) {
  // F(θ) = E_{d^π}[F(θ, x)] (eq. 18–19); F(θ, x) is quadratic in x, so the average needs only
  // the first two moments of d^π: with x ~ N(m, Σ_d − mmᵀ), the points m ± √n·L e_i
  // reproduce them exactly.
  const LinearQuadraticSystem system = CartPole();
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const DiscountedLqReference ref(system, policy);
  const Eigen::MatrixXd second = ref.StateSecondMoment();
  const Eigen::VectorXd mean = ref.StateMean();
  const Eigen::MatrixXd L = (second - mean * mean.transpose()).llt().matrixL();
  Eigen::MatrixXd average = Eigen::MatrixXd::Zero(5, 5);
  for (int i = 0; i < 4; ++i) {
    for (const double sign : {-1.0, 1.0}) {
      average += policy.PointFisher(mean + sign * 2.0 * L.col(i)) / 8.0;
    }
  }
  EXPECT_MATRICES_NEAR(ref.Fisher(), average, kRoundOff);
}

TEST(DiscountedLqReference, RefusesAPolicyWhoseCostDoesNotExist) {
  // Provenance: K = [100, 15, −90, −25] gives ρ(A+BK) = 1.0318 > 1/√0.95 = 1.0260.
  const GaussianLinearPolicy policy(Eigen::RowVector4d(100, 15, -90, -25), Eigen::VectorXd::Zero(1),
                                    kPaperSigmaMin);
  {
    const std::string refusal =
        testing::RefusalOf([&] { DiscountedLqReference(CartPole(), policy); });
    const std::string& message = refusal;
    EXPECT_NE(message.find("rho(A+BK) = 1.03184"), std::string::npos) << message;
    EXPECT_NE(message.find("1/sqrt(gamma) = 1.02598"), std::string::npos) << message;
  }
}

TEST(DiscountedLqReference, RefusesGammaOne) {
  EXPECT_THROW(DiscountedLqReference(CartPole(1.0), CartPoleCentrePolicy()), std::invalid_argument);
}

TEST(DiscountedLqReference, RefusesMismatchedDimensions) {
  const GaussianLinearPolicy policy(Eigen::RowVector2d(1, 2), Eigen::VectorXd::Zero(1), 0.1);
  EXPECT_THROW(DiscountedLqReference(CartPole(), policy), std::invalid_argument);
}

}  // namespace discounted_lq_reference_test
}  // namespace natgrad::reference
