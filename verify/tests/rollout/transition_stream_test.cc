#include "natgrad/rollout/transition_stream.h"

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"

namespace natgrad {
namespace transition_stream_test {

TEST(TransitionStream, FollowsTheDynamicsAndChainsStates) {
  const LinearQuadraticSystem system = CartPole();
  TransitionStream stream(system, nullptr, RandomSeed{81, 0});
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  Transition previous = stream.Next(policy);
  for (int t = 0; t < 100; ++t) {
    const Transition next = stream.Next(policy);
    EXPECT_EQ(next.x, previous.x_next);  // no resets without a region
    EXPECT_DOUBLE_EQ(next.cost, system.Cost(next.x, next.u));
    EXPECT_FALSE(next.reset);
    previous = next;
  }
  EXPECT_EQ(stream.steps(), 101);
  EXPECT_EQ(stream.resets(), 0);
}

TEST(TransitionStream, ResetsWhenTheStateLeavesTheRegion) {
  // A region no state can stay in: every transition resets, and the next one starts at a
  // fresh draw from p(x_0), not at x_{t+1}.
  TransitionStream stream(
      CartPole(), [](const Eigen::VectorXd&) { return false; }, RandomSeed{82, 0});
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  Transition previous = stream.Next(policy);
  EXPECT_TRUE(previous.reset);
  const Transition next = stream.Next(policy);
  EXPECT_NE(next.x, previous.x_next);
  EXPECT_EQ(stream.resets(), 2);
}

TEST(TransitionStream, SameStreamGivesTheSameTransitions) {
  TransitionStream a(CartPole(), CartPoleAcceptableRegion{}, RandomSeed{83, 1});
  TransitionStream b(CartPole(), CartPoleAcceptableRegion{}, RandomSeed{83, 1});
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  for (int t = 0; t < 500; ++t) ASSERT_EQ(a.Next(policy).x_next, b.Next(policy).x_next);
}

}  // namespace transition_stream_test
}  // namespace natgrad
