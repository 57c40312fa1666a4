// The discounted finite-MDP reference as γ → 1, against a 113-bit dense solve: V, J, ∇J, d^π
// and F to the accuracy it states (κ∞(M)·2⁻⁵³), and a refusal naming γ and κ where a chain of
// two recurrent classes makes that accuracy impossible.
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <boost/multiprecision/cpp_bin_float.hpp>
#include <boost/multiprecision/eigen.hpp>
#include <gtest/gtest.h>

#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/verify/random_mdp.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace discount_near_one_test {

using Quad = boost::multiprecision::cpp_bin_float_quad;
using QuadVector = Eigen::Matrix<Quad, Eigen::Dynamic, 1>;
using QuadMatrix = Eigen::Matrix<Quad, Eigen::Dynamic, Eigen::Dynamic>;

constexpr double kUnitRoundOff = 0x1p-53;
// The reference promises a relative error of about κ∞(M)·u; 64 covers the O(S) sums that
// follow the solves (S ≤ 12 here).
constexpr double kSafety = 64.0;

// Quad-precision ground truth from the plain formulas (I − γP_π)V = c_π, Q = c + γP_aV,
// (I − γP_πᵀ)η = p₀, ∇J = Σ η π ∇log π Q: its 113 bits leave ≥ 60 after the cancellation of
// size 1/(1 − γ) ≤ 2⁵³ that costs double precision everything.
struct QuadReference {
  QuadVector V, eta, gradient;
  QuadMatrix advantage, fisher;  // Q − V (S×A), F
  Quad J;
};

// Rows of doubles sum to 1 only to rounding, and as γ → 1 a row sum of 1 − δ acts as a discount
// γ(1 − δ): a change of δ/(1 − γ) in V. The reference takes P_a and π(·|s) as exactly
// stochastic (its identities use P1 = 1, Σ_a π∇log π = 0), so the truth divides each row of
// P_a and each π(·|s) by its sum, in quad precision.
QuadMatrix Stochastic(QuadMatrix P) {
  for (Eigen::Index s = 0; s < P.rows(); ++s) P.row(s) /= P.row(s).sum();
  return P;
}

QuadReference SolveInQuad(const FiniteMdp& mdp, const GibbsPolicy& policy) {
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();
  const Quad gamma = mdp.gamma();
  std::vector<QuadMatrix> P;
  QuadMatrix pi(S, A);
  for (Eigen::Index a = 0; a < A; ++a) {
    P.push_back(Stochastic(Eigen::MatrixXd(mdp.P(a)).cast<Quad>()));
  }
  for (Eigen::Index s = 0; s < S; ++s) pi.row(s) = policy.Probabilities(s).transpose().cast<Quad>();
  pi = Stochastic(pi);
  QuadMatrix P_pi = QuadMatrix::Zero(S, S);
  QuadVector c_pi = QuadVector::Zero(S);
  for (Eigen::Index s = 0; s < S; ++s) {
    for (Eigen::Index a = 0; a < A; ++a) {
      c_pi(s) += pi(s, a) * Quad(mdp.costs()(s, a));
      P_pi.row(s) += pi(s, a) * P[a].row(s);
    }
  }
  const QuadMatrix I_minus = QuadMatrix::Identity(S, S) - gamma * P_pi;
  QuadReference q;
  q.V = I_minus.partialPivLu().solve(c_pi);
  q.eta = I_minus.transpose().partialPivLu().solve(mdp.start().cast<Quad>());
  q.J = mdp.start().cast<Quad>().dot(q.V);
  q.advantage = QuadMatrix::Zero(S, A);
  q.gradient = QuadVector::Zero(k);
  q.fisher = QuadMatrix::Zero(k, k);
  for (Eigen::Index a = 0; a < A; ++a) {
    q.advantage.col(a) = mdp.costs().col(a).cast<Quad>() + gamma * (P[a] * q.V) - q.V;
  }
  for (Eigen::Index s = 0; s < S; ++s) {
    for (Eigen::Index a = 0; a < A; ++a) {
      const QuadVector score = policy.Score(s, a).cast<Quad>();
      q.gradient += q.eta(s) * pi(s, a) * q.advantage(s, a) * score;
      q.fisher += (1 - gamma) * q.eta(s) * pi(s, a) * score * score.transpose();
    }
  }
  return q;
}

// max |x − x_quad| / max |x_quad|.
template <typename Derived, typename QuadDerived>
double RelativeGap(const Eigen::MatrixBase<Derived>& x,
                   const Eigen::MatrixBase<QuadDerived>& exact) {
  const Quad scale = exact.cwiseAbs().maxCoeff();
  return static_cast<double>((x.template cast<Quad>() - exact).cwiseAbs().maxCoeff() / scale);
}

void ExpectQuadAccuracy(const FiniteMdp& mdp, const GibbsPolicy& policy) {
  const FiniteMdpReference ref(mdp, policy);
  const QuadReference quad = SolveInQuad(mdp, policy);
  const double tolerance = kSafety * ref.Condition() * kUnitRoundOff;
  const std::string where = "gamma = 1 - " + std::to_string(1.0 - mdp.gamma()) +
                            ", kappa = " + std::to_string(ref.Condition());
  EXPECT_LE(ref.Condition(), 1e4) << where;  // the chain mixes: the stated accuracy is fine
  EXPECT_LE(RelativeGap(ref.V(), quad.V), tolerance) << where;
  EXPECT_LE(std::abs(static_cast<double>((Quad(ref.J()) - quad.J) / quad.J)), tolerance) << where;
  EXPECT_LE(RelativeGap(ref.Gradient(), quad.gradient), tolerance) << where;
  EXPECT_LE(RelativeGap(ref.StateDistribution(), (1 - Quad(mdp.gamma())) * quad.eta), tolerance)
      << where;
  EXPECT_LE(RelativeGap(ref.Fisher(), quad.fisher), tolerance) << where;
}

FiniteMdp WithGamma(const FiniteMdp& mdp, double gamma) {
  std::vector<FiniteMdp::Transitions> transitions;
  for (Eigen::Index a = 0; a < mdp.action_count(); ++a) transitions.push_back(mdp.P(a));
  return FiniteMdp(std::move(transitions), mdp.costs(), mdp.start(), gamma);
}

FiniteMdp::Transitions Dense(const Eigen::MatrixXd& P) { return P.sparseView(); }

const std::vector<double> kGammas = {1 - 1e-6, 1 - 1e-9, 1 - 1e-12, 1 - 0x1p-50, 1 - 0x1p-53};

TEST(DiscountNearOne, OneStateTwoActionsIsExactUpToTheLastDoubleBelowOne) {
  // c = (1, 2), φ = (1, 0), θ = 0: π = (½, ½), J = 1.5/(1 − γ), ∇J = (¼·1 − ¼·2)/(1 − γ), F = ¼;
  // 1 − γ = 2⁻ᵏ is exact. The earlier route (Q − V of V ≈ 1.35e16) printed ∇J = 0 at k = 53.
  for (const int k : {4, 20, 40, 50, 53}) {
    const double gamma = 1.0 - std::ldexp(1.0, -k);
    const FiniteMdp mdp({Dense(Eigen::MatrixXd::Ones(1, 1)), Dense(Eigen::MatrixXd::Ones(1, 1))},
                        Eigen::RowVector2d(1.0, 2.0), Eigen::VectorXd::Ones(1), gamma);
    const GibbsPolicy policy(1, 2, Eigen::Vector2d(1.0, 0.0), Eigen::VectorXd::Zero(1));
    const FiniteMdpReference ref(mdp, policy);
    const double scale = std::ldexp(1.0, k);
    EXPECT_DOUBLE_EQ(ref.J(), 1.5 * scale) << "k " << k;
    EXPECT_DOUBLE_EQ(ref.Gradient()(0), -0.25 * scale) << "k " << k;
    EXPECT_DOUBLE_EQ(ref.Fisher()(0, 0), 0.25) << "k " << k;
    EXPECT_DOUBLE_EQ(ref.CompatibleWeights()(0), -1.0) << "k " << k;
  }
}

TEST(DiscountNearOne, RandomMdpsMatchQuadPrecision) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    RandomEngine engine = RandomStream(seed, 0);
    const verify::RandomMdp r =
        verify::DrawRandomMdp({.states = 12, .actions = 3, .features = 4, .gamma = 0.9}, engine);
    for (const double gamma : kGammas) {
      SCOPED_TRACE("seed " + std::to_string(seed));
      ExpectQuadAccuracy(WithGamma(r.mdp, gamma), r.policy);
    }
  }
}

// State 0 is left for good (to 1 or 2 by the action) and 1 ⇄ 2 forever: the start is transient,
// so pinning it leaves M nearly singular as γ → 1, and the reference pins d^π's mode instead.
TEST(DiscountNearOne, ATransientStartIsNotThePin) {
  Eigen::MatrixXd to_one = Eigen::MatrixXd::Zero(3, 3), to_two = Eigen::MatrixXd::Zero(3, 3);
  to_one << 0, 1, 0, 0, 0.3, 0.7, 0, 0.6, 0.4;
  to_two << 0, 0, 1, 0, 0.5, 0.5, 0, 1, 0;
  Eigen::MatrixXd costs(3, 2);
  costs << 1, 3, 0.5, 2, 4, 0;
  Eigen::MatrixXd features(6, 2);
  features << 1, 0, 0, 1, 0.5, -1, 1, 2, -1, 0.3, 0.2, 1;
  const GibbsPolicy policy(3, 2, features, Eigen::Vector2d(0.4, -0.7));
  for (const double gamma : kGammas) {
    ExpectQuadAccuracy(
        FiniteMdp({Dense(to_one), Dense(to_two)}, costs, Eigen::Vector3d(1, 0, 0), gamma), policy);
  }
}

TEST(DiscountNearOne, TheEarlierRouteFailsTheSameTolerance) {
  // Negative control: V from I − γP_π in double and ∇J weighed by Q = c + γP_aV, at
  // γ = 1 − 1e-12, misses the quad gradient by far more than the tolerance met above.
  RandomEngine engine = RandomStream(1, 0);
  const verify::RandomMdp r =
      verify::DrawRandomMdp({.states = 12, .actions = 3, .features = 4, .gamma = 0.9}, engine);
  const FiniteMdp mdp = WithGamma(r.mdp, 1 - 1e-12);
  const double gamma = mdp.gamma();
  Eigen::MatrixXd P_pi = Eigen::MatrixXd::Zero(12, 12);
  Eigen::VectorXd c_pi = Eigen::VectorXd::Zero(12);
  for (Eigen::Index s = 0; s < 12; ++s) {
    const Eigen::VectorXd pi = r.policy.Probabilities(s);
    for (Eigen::Index a = 0; a < 3; ++a) {
      c_pi(s) += pi(a) * mdp.costs()(s, a);
      P_pi.row(s) += pi(a) * Eigen::MatrixXd(mdp.P(a)).row(s);
    }
  }
  const Eigen::MatrixXd I_minus = Eigen::MatrixXd::Identity(12, 12) - gamma * P_pi;
  const Eigen::VectorXd V = I_minus.partialPivLu().solve(c_pi);
  const Eigen::VectorXd eta = I_minus.transpose().partialPivLu().solve(mdp.start());
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(4);
  for (Eigen::Index s = 0; s < 12; ++s) {
    const Eigen::VectorXd pi = r.policy.Probabilities(s);
    for (Eigen::Index a = 0; a < 3; ++a) {
      const double q = mdp.costs()(s, a) + gamma * Eigen::MatrixXd(mdp.P(a)).row(s).dot(V);
      gradient += eta(s) * pi(a) * q * r.policy.Score(s, a);
    }
  }
  const double gap = RelativeGap(gradient, SolveInQuad(mdp, r.policy).gradient);
  EXPECT_GT(gap, 1e-6) << "the plain route's gradient is off by only " << gap;
}

TEST(DiscountNearOne, TwoRecurrentClassesAreRefusedNamingGammaAndTheCondition) {
  // Two absorbing states with the start split: V's two levels part as 1/(1 − γ), M has
  // κ∞ ≈ 2/(1 − γ), and past kMaxCondition no accuracy can be promised.
  const FiniteMdp::Transitions stay = Dense(Eigen::MatrixXd::Identity(2, 2));
  const GibbsPolicy policy(2, 2, Eigen::Vector4d(1, 0, 0, 1), Eigen::VectorXd::Zero(1));
  const Eigen::MatrixXd costs = Eigen::Matrix2d{{1, 2}, {3, 4}};
  EXPECT_NO_THROW(
      FiniteMdpReference(FiniteMdp({stay, stay}, costs, Eigen::Vector2d(0.5, 0.5), 0.99), policy));
  const std::string refusal = testing::RefusalOf([&] {
    FiniteMdpReference(FiniteMdp({stay, stay}, costs, Eigen::Vector2d(0.5, 0.5), 1 - 1e-12),
                       policy);
  });
  EXPECT_NE(refusal.find("gamma = 0.999999999999"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("has condition number"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("more than one recurrent class"), std::string::npos) << refusal;
}

}  // namespace discount_near_one_test
}  // namespace natgrad::reference
