#include "natgrad/estimators/lstdq_critic.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/rollout/transition_stream.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace lstdq_critic_test {

// Deterministic transitions: the Bellman equation (28) holds sample by sample, so LSTD-Q is
// exact once A is invertible; what is left is the round-off of a d = 16 solve.
constexpr double kExactTolerance = 1e-6;
// Rank-one updates and fresh LU solves of the same A, b differ only by round-off drift.
constexpr double kRankOneTolerance = 1e-8;

void Feed(LstdqCritic& critic, TransitionStream& stream, const GaussianLinearPolicy& policy,
          long long transitions) {
  for (long long i = 0; i < transitions; ++i) UpdateCritic(critic, policy, stream.Next(policy));
}

TEST(LstdqCritic, IsExactForDeterministicTransitions) {
  // Provenance: the cart-pole with Σ_T = 0, the centre policy, γ ∈ {0.95, 0.99}, λ ∈ {0, 0.7},
  // resets on; targets from DiscountedLqReference (w = (1−γ)F⁻¹∇J, v from P and c).
  for (double gamma : {0.95, 0.99}) {
    for (double lambda : {0.0, 0.7}) {
      const LinearQuadraticSystem system = CartPoleWithNoiseScale(gamma, 0.0);
      const GaussianLinearPolicy policy = CartPoleCentrePolicy();
      const reference::DiscountedLqReference ref(system, policy);
      LstdqCritic critic(QuadraticFeatureCount(4), 5, {.gamma = gamma, .lambda = lambda});
      TransitionStream stream(system, CartPoleAcceptableRegion{}, RandomSeed{51, 0});
      Feed(critic, stream, policy, 2000);
      ASSERT_TRUE(critic.solved());
      EXPECT_MATRICES_NEAR(critic.w(), ref.CompatibleWeights(), kExactTolerance)
          << "gamma " << gamma << " lambda " << lambda;
      EXPECT_MATRICES_NEAR(critic.v(), QuadraticWeights(ref.P(), ref.value_constant()),
                           kExactTolerance);
    }
  }
}

TEST(LstdqCritic, RankOneUpdatesAgreeWithFreshSolves) {
  // Provenance: the paper's noisy cart-pole, 5000 transitions, refresh only every 4096.
  const LinearQuadraticSystem system = CartPole(0.95);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  LstdqCritic fast(QuadraticFeatureCount(4), 5, {.gamma = 0.95, .lambda = 0.5});
  LstdqCritic naive(QuadraticFeatureCount(4), 5, {.gamma = 0.95, .lambda = 0.5, .rank_one = false});
  TransitionStream a(system, CartPoleAcceptableRegion{}, RandomSeed{52, 0});
  TransitionStream b(system, CartPoleAcceptableRegion{}, RandomSeed{52, 0});
  Feed(fast, a, policy, 5000);
  Feed(naive, b, policy, 5000);
  EXPECT_MATRICES_NEAR(fast.w(), naive.w(), kRankOneTolerance);
  EXPECT_MATRICES_NEAR(fast.v(), naive.v(), kRankOneTolerance);
}

TEST(LstdqCritic, ErrorShrinksLikeOneOverRootN) {
  // With the actor frozen and no resets the error of w is O_p(1/√n): quadrupling the
  // transitions should halve it. Provenance: the cart-pole with Σ_T scaled by 1e-3 (so the
  // 1/√n regime starts within 10⁵ steps), 8 seeds, n = 8 000 → 32 000 → 128 000. The median
  // of the 8 ratios must lie in [0.3, 0.75] (the expected 0.5 with room for 8-seed scatter).
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.95, 1e-3);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Eigen::VectorXd target =
      reference::DiscountedLqReference(system, policy).CompatibleWeights();
  std::vector<double> ratios;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    LstdqCritic critic(QuadraticFeatureCount(4), 5, {.gamma = 0.95});
    TransitionStream stream(system, nullptr, RandomSeed{53, seed});
    std::vector<double> errors;
    long long fed = 0;
    for (long long n : {8000, 32000, 128000}) {
      Feed(critic, stream, policy, n - fed);
      fed = n;
      errors.push_back((critic.w() - target).norm());
    }
    ratios.push_back(errors[1] / errors[0]);
    ratios.push_back(errors[2] / errors[1]);
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double median = ratios[ratios.size() / 2];
  std::cout << "median error ratio per 4x transitions: " << median << " (1/sqrt(4) = 0.5)\n";
  EXPECT_GE(median, 0.3);
  EXPECT_LE(median, 0.75);
}

TEST(LstdqCritic, ForgettingScalesStatisticsWithoutMovingTheSolution) {
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.95, 0.0);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  LstdqCritic critic(QuadraticFeatureCount(4), 5, {.gamma = 0.95});
  TransitionStream stream(system, nullptr, RandomSeed{54, 0});
  Feed(critic, stream, policy, 500);
  const Eigen::VectorXd before = critic.w();
  critic.Forget(0.5);  // A and b both halve: A⁻¹b is unchanged
  EXPECT_MATRICES_NEAR(critic.w(), before, 1e-12);
  critic.Forget(0.0);
  EXPECT_FALSE(critic.solved());
  EXPECT_EQ(critic.w(), Eigen::VectorXd::Zero(5));
  EXPECT_THROW(critic.Forget(1.5), std::invalid_argument);
}

TEST(LstdqCritic, RefusesBadOptionsAndInputs) {
  EXPECT_THROW(LstdqCritic(11, 5, {.gamma = 0.0}), std::invalid_argument);
  EXPECT_THROW(LstdqCritic(11, 5, {.lambda = 2.0}), std::invalid_argument);
  LstdqCritic critic(11, 5, {});
  EXPECT_THROW(critic.Update(Eigen::VectorXd::Zero(10), Eigen::VectorXd::Zero(5), 1.0,
                             Eigen::VectorXd::Zero(11)),
               std::invalid_argument);
  EXPECT_THROW(critic.Update(Eigen::VectorXd::Zero(11), Eigen::VectorXd::Zero(5), NAN,
                             Eigen::VectorXd::Zero(11)),
               std::invalid_argument);
}

}  // namespace lstdq_critic_test
}  // namespace natgrad
