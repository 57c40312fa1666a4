// The average-cost references against independent routes: dense linear algebra and power
// iteration for d, the Poisson equation's residual for h, the vanishing-discount expansion
// (1 − γ)J_γ = η + (1 − γ)p₀ᵀh + O((1 − γ)²) for both, Richardson differences for ∇η, the
// derivative of the one-step expectation for GPOMDP's ∇_βη, a hand computation on footnote 2's
// MDP, and the refusal of a chain with two recurrent classes.
#include "natgrad/reference/average_cost_mdp_reference.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "natgrad/model/baxter_three_state.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace average_cost_mdp_reference_test {

constexpr double kRoundOff = 1e-11;          // sparse LU against dense routes, S ≤ 40
constexpr double kGradientTolerance = 1e-7;  // analytic against Richardson differences

// Provenance: verify::DrawRandomMdp on RandomStream(seed, 0), 3 successors per (s, a): every
// policy's chain is irreducible with probability 1 (the random successors connect the states).
verify::RandomMdp MakeRandomMdp(Eigen::Index S, std::uint64_t seed) {
  RandomEngine engine = RandomStream(seed, 0);
  return verify::DrawRandomMdp({.states = S, .actions = 3, .features = 4, .gamma = 0.9}, engine);
}

// P_π and c_π densely, written out here rather than taken from the reference.
struct DenseChain {
  Eigen::MatrixXd P;
  Eigen::VectorXd c;
};
DenseChain Dense(const FiniteMdp& mdp, const GibbsPolicy& policy) {
  const Eigen::Index S = mdp.state_count();
  DenseChain chain{Eigen::MatrixXd::Zero(S, S), Eigen::VectorXd::Zero(S)};
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::VectorXd pi = policy.Probabilities(s);
    for (Eigen::Index a = 0; a < mdp.action_count(); ++a) {
      chain.P.row(s) += pi(a) * Eigen::MatrixXd(mdp.P(a)).row(s);
      chain.c(s) += pi(a) * mdp.costs()(s, a);
    }
  }
  return chain;
}

TEST(AverageCostMdpReference, StationaryDistributionIsTheLimitOfPowerIteration) {
  const verify::RandomMdp r = MakeRandomMdp(30, 1);
  const AverageCostMdpReference ref(r.mdp, r.policy);
  const DenseChain chain = Dense(r.mdp, r.policy);
  Eigen::RowVectorXd d = Eigen::RowVectorXd::Constant(30, 1.0 / 30.0);
  for (int i = 0; i < 2000; ++i) d = d * chain.P;  // contraction: the chain mixes in ~10 steps
  EXPECT_MATRICES_NEAR(ref.StationaryDistribution(), d.transpose(), kRoundOff);
  EXPECT_NEAR(ref.eta(), d.dot(chain.c), kRoundOff);
}

TEST(AverageCostMdpReference, DifferentialValueSolvesThePoissonEquation) {
  const verify::RandomMdp r = MakeRandomMdp(30, 2);
  const AverageCostMdpReference ref(r.mdp, r.policy);
  const DenseChain chain = Dense(r.mdp, r.policy);
  const Eigen::VectorXd& h = ref.DifferentialValue();
  const Eigen::VectorXd residual =
      h - chain.P * h - chain.c + Eigen::VectorXd::Constant(30, ref.eta());
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), kRoundOff);
  EXPECT_NEAR(ref.StationaryDistribution().dot(h), 0.0, kRoundOff);
  // Q(s, a) averages to h(s) under π: Σ_a π(a|s)(c − η + P_a h) = c_π − η + P_π h = h.
  for (Eigen::Index s = 0; s < 30; ++s) {
    EXPECT_NEAR(r.policy.Probabilities(s).dot(ref.Q().row(s)), h(s), kRoundOff);
  }
}

TEST(AverageCostMdpReference, AgreesWithTheVanishingDiscountExpansion) {
  // (1 − γ)J_γ = η + (1 − γ)p₀ᵀh + O((1 − γ)²): with the first-order term removed the error
  // falls 100-fold per 10-fold smaller 1 − γ (asserted: at least 50-fold, and below 1e-6).
  const verify::RandomMdp r = MakeRandomMdp(20, 3);
  const AverageCostMdpReference ref(r.mdp, r.policy);
  std::vector<double> errors;
  for (const double one_minus_gamma : {1e-2, 1e-3}) {
    const FiniteMdp discounted({r.mdp.P(0), r.mdp.P(1), r.mdp.P(2)}, r.mdp.costs(), r.mdp.start(),
                               1.0 - one_minus_gamma);
    const double normalised = one_minus_gamma * FiniteMdpReference(discounted, r.policy).J();
    errors.push_back(std::abs(normalised - ref.eta() -
                              one_minus_gamma * r.mdp.start().dot(ref.DifferentialValue())));
  }
  EXPECT_GT(errors[0] / errors[1], 50.0) << errors[0] << " " << errors[1];
  EXPECT_LT(errors[1], 1e-6);
}

TEST(AverageCostMdpReference, GradientMatchesRichardsonDifferences) {
  const verify::RandomMdp r = MakeRandomMdp(15, 4);
  const AverageCostMdpReference ref(r.mdp, r.policy);
  const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return AverageCostMdpReference(r.mdp, r.policy.WithTheta(theta)).eta();
      },
      r.policy.theta());
  EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance);
}

TEST(AverageCostMdpReference, TraceGradientIsTheDerivativeOfTheOneStepExpectation) {
  // ∇_βη = dᵀ∇c_π + β dᵀ(∇P_π)V_β with V_β = (I − βP_π)⁻¹c_π held fixed: the derivatives of
  // the dense P_π(θ) and c_π(θ) by Richardson differences, one entry of θ at a time.
  const verify::RandomMdp r = MakeRandomMdp(12, 5);
  const AverageCostMdpReference ref(r.mdp, r.policy);
  const Eigen::VectorXd& d = ref.StationaryDistribution();
  const Eigen::VectorXd theta = r.policy.theta();
  for (const double beta : {0.0, 0.5, 0.9, 0.99}) {
    const DenseChain chain = Dense(r.mdp, r.policy);
    const Eigen::VectorXd V_beta =
        (Eigen::MatrixXd::Identity(12, 12) - beta * chain.P).lu().solve(chain.c);
    const verify::RichardsonGradient one_step = verify::RichardsonDifferentiate(
        [&](const Eigen::VectorXd& t) {
          const DenseChain moved = Dense(r.mdp, r.policy.WithTheta(t));
          return d.dot(moved.c + beta * moved.P * V_beta);
        },
        theta);
    EXPECT_MATRICES_NEAR(ref.DiscountedTraceGradient(beta), one_step.gradient, kGradientTolerance)
        << "beta " << beta;
  }
  // β → 1: the bias vanishes, ∇_βη − ∇η = O(1 − β).
  const double far = (ref.DiscountedTraceGradient(0.99) - ref.Gradient()).norm();
  const double near = (ref.DiscountedTraceGradient(0.9999) - ref.Gradient()).norm();
  EXPECT_LT(near, 0.02 * far) << far << " " << near;
  EXPECT_EQ(testing::RefusalOf([&] { (void)ref.DiscountedTraceGradient(1.0); }),
            "GPOMDP's eligibility discount beta must lie in [0, 1), got 1");
}

TEST(AverageCostMdpReference, FootnoteTwosMdpByHand) {
  // θ = 0: π = ½ everywhere, P_π rows A → (½, ½, 0), B → (½, 0, ½), C → (½, ½, 0), so
  // d = (1/2, 1/3, 1/6) and the average reward is 1/2 − 1/3 + 8/6 = 3/2: cost −3/2.
  const AverageCostMdpReference ref(BaxterThreeStateMdp(),
                                    BaxterThreeStatePolicy(Eigen::Vector2d::Zero()));
  EXPECT_MATRICES_NEAR(ref.StationaryDistribution(), Eigen::Vector3d(0.5, 1.0 / 3.0, 1.0 / 6.0),
                       1e-14);
  EXPECT_NEAR(ref.eta(), -1.5, 1e-14);
}

TEST(AverageCostMdpReference, RefusesAChainWithTwoRecurrentClasses) {
  // Two absorbing states under every action: η depends on where the chain starts.
  FiniteMdp::Transitions stay(2, 2);
  stay.setIdentity();
  const FiniteMdp mdp({stay, stay}, Eigen::MatrixXd::Identity(2, 2), Eigen::Vector2d(0.5, 0.5),
                      0.9);
  const GibbsPolicy policy(2, 2, Eigen::MatrixXd::Identity(4, 1), Eigen::VectorXd::Zero(1));
  const std::string refusal = testing::RefusalOf([&] { AverageCostMdpReference(mdp, policy); });
  EXPECT_NE(refusal.find("more than one recurrent class"), std::string::npos) << refusal;
}

}  // namespace average_cost_mdp_reference_test
}  // namespace natgrad::reference
