#include "natgrad/estimators/all_action.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace all_action_test {

TEST(AllAction, IsTheWeightedAverageOfPointFishers) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const std::vector<Eigen::VectorXd> states = {Eigen::Vector4d(1, 0, 0.2, 0),
                                               Eigen::Vector4d(0, -1, 0, 0.5)};
  const Eigen::Vector2d weights(1, 3);
  const Eigen::MatrixXd expected =
      (policy.PointFisher(states[0]) + 3 * policy.PointFisher(states[1])) / 4;
  EXPECT_MATRICES_NEAR(AllActionFisher(states, weights, policy), expected, 1e-14);
  EXPECT_THROW(AllActionFisher(states, Eigen::Vector2d(-1, 1), policy), std::invalid_argument);
}

TEST(AllAction, EpisodeEstimateConvergesToTheClosedFormFisher) {
  // Eq. 18 over the normalised d^π, from 2 000 cart-pole episodes of 400 steps (γ^400 < 1e-8)
  // at γ = 0.95: the state second moment's Monte Carlo error at this size is about 2 %;
  // 6 % allows three standard errors.
  const LinearQuadraticSystem system = CartPole(0.95);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const EpisodeSampler sampler(system, policy);
  std::vector<Episode> episodes;
  for (int e = 0; e < 2000; ++e) {
    RandomEngine engine = RandomStream(91, e);
    episodes.push_back(sampler.Sample(400, engine));
  }
  const reference::DiscountedLqReference ref(system, policy);
  EXPECT_MATRICES_NEAR(AllActionFisher(episodes, policy, 0.95), ref.Fisher(), 0.06);
  // Eq. 17: F w/(1−γ) recovers ∇J from the compatible weights.
  EXPECT_MATRICES_NEAR(GradientFromCompatibleWeights(ref.Fisher(), ref.CompatibleWeights(), 0.95),
                       ref.Gradient(), 1e-10);
}

}  // namespace all_action_test
}  // namespace natgrad
