#include "natgrad/rollout/episode.h"

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"

namespace natgrad {
namespace episode_test {

TEST(EpisodeSampler, EpisodeHasNPlusOneStepsAndConsistentCosts) {
  const LinearQuadraticSystem system = CartPole();
  const EpisodeSampler sampler(system, CartPoleCentrePolicy());
  RandomEngine engine = RandomStream(1, 0);
  const Episode e = sampler.Sample(5, engine);
  ASSERT_EQ(e.states.size(), 7u);
  ASSERT_EQ(e.actions.size(), 6u);
  ASSERT_EQ(e.costs.size(), 6u);
  for (int t = 0; t <= 5; ++t) EXPECT_DOUBLE_EQ(e.costs[t], system.Cost(e.states[t], e.actions[t]));
  double expected = 0.0;
  for (int t = 5; t >= 0; --t) expected = e.costs[t] + 0.5 * expected;
  EXPECT_NEAR(e.DiscountedCost(0.5), expected, 1e-12 * expected);
}

TEST(EpisodeSampler, SameStreamGivesTheSameEpisode) {
  const EpisodeSampler sampler(CartPole(), CartPoleCentrePolicy());
  RandomEngine a = RandomStream(9, 2), b = RandomStream(9, 2);
  const Episode first = sampler.Sample(50, a), second = sampler.Sample(50, b);
  EXPECT_EQ(first.costs, second.costs);
}

TEST(EpisodeSampler, RefusesMismatchedPolicyAndNegativeHorizon) {
  EXPECT_THROW(EpisodeSampler(CartPole(), GaussianLinearPolicy(Eigen::RowVector2d(1, 2),
                                                               Eigen::VectorXd::Zero(1), 0.1)),
               std::invalid_argument);
  const EpisodeSampler sampler(CartPole(), CartPoleCentrePolicy());
  RandomEngine engine = RandomStream(1, 0);
  EXPECT_THROW(sampler.Sample(-1, engine), std::invalid_argument);
}

}  // namespace episode_test
}  // namespace natgrad
