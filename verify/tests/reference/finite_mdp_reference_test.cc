#include "natgrad/reference/finite_mdp_reference.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/model/gridworld.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/richardson_gradient.h"
#include "natgrad/verify/seed.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace finite_mdp_reference_test {

constexpr double kRoundOff = 1e-10;          // sparse LU vs dense routes, S ≤ 50
constexpr double kGradientTolerance = 1e-6;  // analytic vs Richardson FD
constexpr double kCriticalZ = 3.891;         // two-sided, false-failure rate 1e-4

using verify::RandomMdp;

// Provenance: verify::DrawRandomMdp on RandomStream(seed, 0), 3 successors per (s, a).
RandomMdp MakeRandomMdp(Eigen::Index S, Eigen::Index A, Eigen::Index k, double gamma,
                        std::uint64_t seed) {
  RandomEngine engine = RandomStream(seed, 0);
  return verify::DrawRandomMdp({.states = S, .actions = A, .features = k, .gamma = gamma}, engine);
}

TEST(FiniteMdpReference, ValueSolvesTheBellmanEquation) {
  const RandomMdp r = MakeRandomMdp(40, 3, 5, 0.95, 1);
  const FiniteMdpReference ref(r.mdp, r.policy);
  // V(s) = Σ_a π(a|s) Q(s, a) (eq. 4) and Q = c + γ P V (eq. 3), by dense arithmetic.
  for (Eigen::Index s = 0; s < 40; ++s) {
    EXPECT_NEAR(ref.V()(s), r.policy.Probabilities(s).dot(ref.Q().row(s)), kRoundOff);
  }
  EXPECT_NEAR(ref.StateDistribution().sum(), 1.0, kRoundOff);
}

TEST(FiniteMdpReference, GradientMatchesRichardson) {
  for (const double gamma : {0.5, 0.9, 0.99}) {
    const RandomMdp r = MakeRandomMdp(12, 3, 4, gamma, 2);
    const FiniteMdpReference ref(r.mdp, r.policy);
    const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
        [&](const Eigen::VectorXd& theta) {
          return FiniteMdpReference(r.mdp, r.policy.WithTheta(theta)).J();
        },
        r.policy.theta());
    EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance) << "gamma " << gamma;
  }
}

TEST(FiniteMdpReference, CompatibleWeightsProjectTheAdvantage) {
  // Eq. 13–17: F w = E_{d^π,π}[∇log π · A^π] with A = Q − V, and that equals (1 − γ)∇J.
  const RandomMdp r = MakeRandomMdp(20, 4, 6, 0.9, 3);
  const FiniteMdpReference ref(r.mdp, r.policy);
  Eigen::VectorXd projection = Eigen::VectorXd::Zero(6);
  for (Eigen::Index s = 0; s < 20; ++s) {
    const Eigen::VectorXd pi = r.policy.Probabilities(s);
    for (Eigen::Index a = 0; a < 4; ++a) {
      projection +=
          ref.StateDistribution()(s) * pi(a) * (ref.Q()(s, a) - ref.V()(s)) * r.policy.Score(s, a);
    }
  }
  EXPECT_MATRICES_NEAR(ref.Fisher() * ref.CompatibleWeights(), projection, kRoundOff);
  EXPECT_MATRICES_NEAR(projection, 0.1 * ref.Gradient(), kRoundOff);
}

TEST(FiniteMdpReference, MonteCarloCostAgreesWithTheExactJ) {
  // 20 000 episodes truncated at N = 400 (γ^400 = 1.6e-18 at γ = 0.9, far below the error);
  // z-test at false-failure rate 1e-4. Negative control: J of the same MDP at γ = 0.92.
  const RandomMdp r = MakeRandomMdp(10, 2, 3, 0.9, 4);
  const FiniteMdpReference ref(r.mdp, r.policy);
  const std::uint64_t seed = verify::SeedFromEnvironment(141);
  double sum = 0.0, sum_sq = 0.0;
  const int episodes = 20000;
  const MdpSampler sampler(r.mdp, r.policy);
  for (int e = 0; e < episodes; ++e) {
    RandomEngine engine = RandomStream(seed, e);
    const double total = sampler.SampleEpisode(400, 0.9, engine).discounted_costs.sum();
    sum += total;
    sum_sq += total * total;
  }
  const double mean = sum / episodes;
  const double se = std::sqrt((sum_sq - episodes * mean * mean) / (episodes - 1) / episodes);
  EXPECT_LE(std::abs(mean - ref.J()) / se, kCriticalZ)
      << "seed " << seed << ": MC " << mean << " ± " << se << ", exact " << ref.J();
  const FiniteMdp wrong({r.mdp.P(0), r.mdp.P(1)}, r.mdp.costs(), r.mdp.start(), 0.92);
  EXPECT_GT(std::abs(mean - FiniteMdpReference(wrong, r.policy).J()) / se, kCriticalZ);
}

TEST(FiniteMdp, RefusesAPolicyOfAnotherShapeNamingBothCounts) {
  const RandomMdp r = MakeRandomMdp(5, 3, 2, 0.9, 6);
  const RandomMdp other = MakeRandomMdp(4, 3, 2, 0.9, 7);
  EXPECT_EQ(testing::RefusalOf([&] { FiniteMdpReference(r.mdp, other.policy); }),
            "policy has 4 states and 3 actions, the MDP 5 and 3");
  EXPECT_THROW(MdpSampler(r.mdp, other.policy), std::invalid_argument);
}

TEST(FiniteMdp, RefusesInvalidModelsNamingTheRule) {
  FiniteMdp::Transitions P(2, 2);
  P.insert(0, 0) = 0.5;
  P.insert(0, 1) = 0.4;  // row 0 sums to 0.9
  P.insert(1, 1) = 1.0;
  EXPECT_EQ(testing::RefusalOf([&] {
              FiniteMdp({P}, Eigen::MatrixXd::Zero(2, 1), Eigen::Vector2d(0.5, 0.5), 0.9);
            }),
            "transitions[0] row 0 must sum to 1, sums to 0.9");
  P.coeffRef(0, 1) = 0.5;
  EXPECT_THROW(FiniteMdp({P}, Eigen::MatrixXd::Zero(2, 1), Eigen::Vector2d(0.6, 0.6), 0.9),
               std::invalid_argument);
  EXPECT_THROW(FiniteMdp({P}, Eigen::MatrixXd::Zero(2, 1), Eigen::Vector2d(0.5, 0.5), 1.0),
               std::invalid_argument);
  EXPECT_THROW(FiniteMdp({P, P}, Eigen::MatrixXd::Zero(2, 1), Eigen::Vector2d(0.5, 0.5), 0.9),
               std::invalid_argument);
}

TEST(GibbsPolicy, RefusesCountsThatAreNotSizes) {
  const Eigen::MatrixXd features = Eigen::MatrixXd::Ones(4, 2);
  // (2⁶² + 1)·4 wraps round to 4 rows: unchecked, state 1 reads past the features.
  const Eigen::Index wraps = (Eigen::Index{1} << 62) + 1;
  EXPECT_NE(testing::RefusalOf([&] {
              GibbsPolicy(wraps, 4, features, Eigen::Vector2d::Zero());
            }).find("features' rows S·A = 4611686018427387905·4 is not a size"),
            std::string::npos);
  EXPECT_EQ(testing::RefusalOf([&] { GibbsPolicy(-1, -4, features, Eigen::Vector2d::Zero()); }),
            "states S must be >= 1, got -1");
  EXPECT_EQ(testing::RefusalOf([&] { GibbsPolicy(2, 0, features, Eigen::Vector2d::Zero()); }),
            "actions A must be >= 1, got 0");
}

TEST(GibbsPolicy, IsANormalisedSoftmaxWithZeroMeanScore) {
  const RandomMdp r = MakeRandomMdp(5, 3, 2, 0.9, 5);
  const GibbsPolicy extreme = r.policy.WithTheta(Eigen::Vector2d(800, -800));
  for (Eigen::Index s = 0; s < 5; ++s) {
    const Eigen::VectorXd pi = extreme.Probabilities(s);
    EXPECT_TRUE(pi.allFinite());
    EXPECT_NEAR(pi.sum(), 1.0, 1e-15);
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(2);
    const Eigen::VectorXd p = r.policy.Probabilities(s);
    for (Eigen::Index a = 0; a < 3; ++a) mean += p(a) * r.policy.Score(s, a);
    EXPECT_LT(mean.norm(), 1e-14);
    for (Eigen::Index a = 0; a < 3; ++a) {
      EXPECT_LT((r.policy.Scores(s).col(a) - r.policy.Score(s, a)).norm(), 1e-15);
    }
  }
}

}  // namespace finite_mdp_reference_test
}  // namespace natgrad::reference

namespace natgrad {
namespace finite_mdp_reference_test {

TEST(Gridworld, IsAValidMdpWithAnAbsorbingFreeGoal) {
  // 5×4 grid, slip 0.2, γ = 0.9: the goal (top right) costs nothing and never leaves, every
  // other cell costs 1 per step, so 0 ≤ V ≤ 1/(1 − γ) and V is 0 exactly at the goal.
  const FiniteMdp mdp = Gridworld(5, 4, 0.2, 0.9);
  EXPECT_EQ(mdp.state_count(), 20);
  EXPECT_EQ(mdp.action_count(), 4);
  const GibbsPolicy policy(20, 4, GridworldFeatures(5, 4), Eigen::VectorXd::Zero(12));
  const reference::FiniteMdpReference ref(mdp, policy);
  EXPECT_NEAR(ref.V()(19), 0.0, 1e-12);
  EXPECT_GE(ref.V().minCoeff(), -1e-12);
  EXPECT_LE(ref.V().maxCoeff(), 10.0 + 1e-12);
  // Pointing every cell north and east lowers the cost.
  Eigen::VectorXd towards_goal = Eigen::VectorXd::Zero(12);
  towards_goal(0) = towards_goal(3) = 3.0;
  EXPECT_LT(reference::FiniteMdpReference(mdp, policy.WithTheta(towards_goal)).J(), ref.J());
  EXPECT_THROW(Gridworld(0, 3, 0.1, 0.9), std::invalid_argument);
  EXPECT_THROW(Gridworld(3, 3, 1.5, 0.9), std::invalid_argument);
}

}  // namespace finite_mdp_reference_test
}  // namespace natgrad
