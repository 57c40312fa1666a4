#include "natgrad/learners/policy_improvement.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "natgrad/verify/random_lq_problem.h"

namespace natgrad {
namespace policy_improvement_test {

// Greedy means ∂Q^π(x, u)/∂u = 0 at u = K'x for every x. Q comes from DiscountedLqReference
// (cost plus γE[V(x')]), not from the H and E of the improvement's derivation; central
// differences of a quadratic are exact up to round-off, of order 1e-7 relative here.
void ExpectGreedy(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                  const GaussianLinearPolicy& improved, RandomEngine& engine) {
  const reference::DiscountedLqReference ref(system, policy);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd x = StandardNormalVector(system.state_dim(), engine);
    const Eigen::VectorXd u = improved.K() * x;
    for (Eigen::Index i = 0; i < u.size(); ++i) {
      const double h = 1e-3 * (1.0 + u.norm());
      Eigen::VectorXd up = u, down = u;
      up(i) += h;
      down(i) -= h;
      const double slope = (ref.Q(x, up) - ref.Q(x, down)) / (2.0 * h);
      const double curvature = (ref.Q(x, up) - 2.0 * ref.Q(x, u) + ref.Q(x, down)) / (h * h);
      EXPECT_LT(std::abs(slope), 1e-5 * curvature * (1.0 + u.norm())) << "dQ/du_" << i << " at K'x";
    }
  }
}

TEST(PolicyImprovement, IsTheGreedyPolicyOfQWithTheExactCompatibleWeights) {
  // Random systems with two actions and unequal σ_i, so that the per-row scaling 1/(2σ_i²)
  // of w_K is tested; the cart-pole's centre policy.
  RandomEngine engine = RandomSeed{71, 0}.Engine();
  for (int k = 0; k < 4; ++k) {
    verify::RandomLqOptions options;
    options.state_dim = 3;
    options.action_dim = 2;
    const verify::RandomLqProblem p = verify::DrawRandomLqProblem(options, engine);
    const GaussianLinearPolicy policy(p.policy.K(), Eigen::Vector2d(-0.5, 1.5), 0.1);
    const reference::DiscountedLqReference ref(p.system, policy);
    ExpectGreedy(p.system, policy,
                 PolicyImprovement(p.system, policy).Improve(ref.CompatibleWeights()), engine);
  }
  const LinearQuadraticSystem cart = CartPole(0.99);
  const GaussianLinearPolicy centre = CartPoleCentrePolicy();
  const reference::DiscountedLqReference ref(cart, centre);
  ExpectGreedy(cart, centre, PolicyImprovement(cart, centre).Improve(ref.CompatibleWeights()),
               engine);
}

TEST(PolicyImprovement, IteratedWithExactWeightsReachesTheRiccatiGain) {
  // Hewer's policy iteration converges quadratically: 8 steps from the centre policy reach
  // the Riccati solver's K* (an independent route, by the stable invariant subspace) to
  // round-off, 1e-9 of ‖K*‖ ≈ 100.
  const LinearQuadraticSystem system = CartPole(0.99);
  GaussianLinearPolicy policy = CartPoleCentrePolicy();
  for (int step = 0; step < 8; ++step) {
    const reference::DiscountedLqReference ref(system, policy);
    policy = PolicyImprovement(system, policy).Improve(ref.CompatibleWeights());
  }
  const Eigen::MatrixXd K_opt = reference::SolveDiscountedRiccati(system).K;
  EXPECT_LT((policy.K() - K_opt).norm(), 1e-9 * K_opt.norm());
  EXPECT_EQ(policy.eta(), CartPoleCentrePolicy().eta());  // η is kept
}

TEST(PolicyImprovement, MovesTheGainByTheCriticsErrorAlone) {
  // At K* the exact gain weights vanish, so an error Δw in row 0's gain weights moves K by
  // −H⁻¹Δw/(2σ²): a step of twice the error in w moves K twice as far (linear in w).
  const LinearQuadraticSystem system = CartPole(0.99);
  const GaussianLinearPolicy optimum(reference::SolveDiscountedRiccati(system).K,
                                     Eigen::VectorXd::Constant(1, 5.0), kPaperSigmaMin);
  const Eigen::VectorXd w = reference::DiscountedLqReference(system, optimum).CompatibleWeights();
  EXPECT_LT(w.head(4).norm(), 1e-9 * w.norm() + 1e-12);
  Eigen::VectorXd error = Eigen::VectorXd::Zero(w.size());
  error(2) = 1e-3;
  const PolicyImprovement improvement(system, optimum);
  const Eigen::MatrixXd once = improvement.Improve(w + error).K() - optimum.K();
  const Eigen::MatrixXd twice = improvement.Improve(w + 2.0 * error).K() - optimum.K();
  EXPECT_GT(once.norm(), 0.0);
  EXPECT_LT((twice - 2.0 * once).norm(), 1e-9 * once.norm());
  EXPECT_THROW(improvement.Improve(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace policy_improvement_test
}  // namespace natgrad
