// The references' advantages A_t = Q_t − V_t over a finite horizon, against an independent
// route: Q_t(x, u) = c(x, u) + γ·J_{N−t−1} of the same policy started from the successor's
// distribution (a reference of its own, through its forward moments), so that differences of A
// over actions are differences of Q; and A's mean over the policy's actions is 0 (exactly, by
// sigma points for the LQ quadratic; by π's weights on an MDP), so A = Q − V.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_horizon_lq_advantages.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/random_mdp.h"

namespace natgrad::reference {
namespace advantages_test {

constexpr double kRoundOff = 1e-9;  // two closed-form routes of O(N) steps, relative to |Q|

// Q_t(x, u) from a reference started at x' ~ N(Ax + Bu, Σ_T), N − t − 1 steps to go.
double LqActionValue(const LinearQuadraticSystem& s, const GaussianLinearPolicy& policy, int N,
                     int t, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
  const double cost = s.Cost(x, u);
  if (t == N) return cost;
  const LinearQuadraticSystem from(s.A(), s.B(), s.Q(), s.R(), s.SigmaT(), s.SigmaT(),
                                   s.A() * x + s.B() * u, s.gamma());
  return cost + s.gamma() * FiniteHorizonLqReference(from, policy, N - t - 1).J();
}

TEST(FiniteHorizonLqAdvantages, DifferencesOverActionsAreThoseOfQAndTheMeanIsZero) {
  RandomEngine engine = RandomStream(17, 0);
  for (int draw = 0; draw < 4; ++draw) {
    verify::RandomLqProblem lq =
        verify::DrawRandomLqProblem({.state_dim = 3, .action_dim = 2, .gamma = 0.9}, engine);
    if (draw % 2 == 1) lq.system = lq.system.WithGamma(1.0);  // the undiscounted episodes too
    const int N = 6;
    const FiniteHorizonLqAdvantages A(lq.system, lq.policy, N);
    for (int t : {0, 3, N}) {
      const Eigen::VectorXd x = StandardNormalVector(3, engine);
      const Eigen::VectorXd u = StandardNormalVector(2, engine),
                            v = StandardNormalVector(2, engine);
      const double dQ = LqActionValue(lq.system, lq.policy, N, t, x, u) -
                        LqActionValue(lq.system, lq.policy, N, t, x, v);
      const double scale = std::abs(LqActionValue(lq.system, lq.policy, N, t, x, u)) + 1.0;
      EXPECT_NEAR(A(t, x, u) - A(t, x, v), dQ, kRoundOff * scale) << "draw " << draw << ", t " << t;
      // Sigma points Kx ± √m·σ_i e_i hold E over u ~ N(Kx, diag σ²) of a quadratic exactly.
      const Eigen::VectorXd mean = lq.policy.Mean(x);
      double average = 0.0;
      for (Eigen::Index i = 0; i < 2; ++i) {
        for (double sign : {-1.0, 1.0}) {
          Eigen::VectorXd point = mean;
          point(i) += sign * std::sqrt(2.0) * lq.policy.Sigma()(i);
          average += A(t, x, point) / 4.0;
        }
      }
      EXPECT_NEAR(average, 0.0, kRoundOff * scale) << "draw " << draw << ", t " << t;
    }
  }
}

TEST(FiniteHorizonLqAdvantages, RefuseTablesPastTheirMemoryAndTimesOutsideTheHorizon) {
  RandomEngine engine = RandomStream(18, 0);
  const verify::RandomLqProblem lq = verify::DrawRandomLqProblem({}, engine);
  EXPECT_FALSE(FiniteHorizonLqAdvantages::Fits(lq.system, 1000, 1000.0));
  EXPECT_THROW(FiniteHorizonLqAdvantages(lq.system, lq.policy, 1000, 1000.0),
               std::invalid_argument);
  const FiniteHorizonLqAdvantages A(lq.system, lq.policy, 4);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(3), u = Eigen::VectorXd::Ones(1);
  EXPECT_THROW((void)A(5, x, u), std::invalid_argument);
  EXPECT_THROW((void)A(-1, x, u), std::invalid_argument);
  EXPECT_THROW((void)A(0, u, u), std::invalid_argument);
}

// Q_t(s, a) from a reference started at P(·|s, a), N − t − 1 steps to go.
double MdpActionValue(const FiniteMdp& mdp, const GibbsPolicy& policy, int N, int t, Eigen::Index s,
                      Eigen::Index a) {
  const double cost = mdp.costs()(s, a);
  if (t == N) return cost;
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index b = 0; b < mdp.action_count(); ++b) P.push_back(mdp.P(b));
  const Eigen::VectorXd next = Eigen::VectorXd(mdp.P(a).row(s).transpose());
  const FiniteMdp from(P, mdp.costs(), next, mdp.gamma());
  return cost + mdp.gamma() * EpisodicMdpReference(from, policy, N - t - 1).J();
}

TEST(EpisodicMdpReference, AdvantagesAreQLessItsPolicyMean) {
  RandomEngine engine = RandomStream(19, 0);
  const verify::RandomMdp r = verify::DrawRandomMdp(
      {.states = 6, .actions = 3, .features = 4, .branching = 3, .gamma = 0.9}, engine);
  const int N = 4;
  const EpisodicMdpReference ref(r.mdp, r.policy, N);
  for (int t = 0; t <= N; ++t) {
    const Eigen::MatrixXd& A = ref.Advantages(t);
    for (Eigen::Index s = 0; s < 6; ++s) {
      const Eigen::VectorXd pi = r.policy.Probabilities(s);
      EXPECT_NEAR(pi.dot(A.row(s).transpose()), 0.0, kRoundOff) << "t " << t << ", s " << s;
      const double dQ =
          MdpActionValue(r.mdp, r.policy, N, t, s, 0) - MdpActionValue(r.mdp, r.policy, N, t, s, 2);
      EXPECT_NEAR(A(s, 0) - A(s, 2), dQ, kRoundOff) << "t " << t << ", s " << s;
    }
  }
  EXPECT_THROW((void)ref.Advantages(N + 1), std::invalid_argument);
}

}  // namespace advantages_test
}  // namespace natgrad::reference
