// Every Options struct validates itself (after Ceres' Solver::Options): the defaults pass, and
// a bad field is refused with its name, the rule and the value; a nested struct's refusal
// carries the member's name.
#include <string>

#include <gtest/gtest.h>

#include "app/experiments/arm_reaching.h"
#include "app/experiments/cart_pole_experiment.h"
#include "natgrad/dmp/dmp_fit.h"
#include "natgrad/estimators/finite_difference.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/learners/episodic_learner.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/refusal.h"

namespace natgrad::app {
namespace options_test {

template <typename Options>
std::string Refusal(const Options& o) {
  return testing::RefusalOf([&] { o.Validate(); });
}

TEST(Options, DefaultsAreValid) {
  EXPECT_EQ(Refusal(StepRule{}), "");
  EXPECT_EQ(Refusal(NacOptions{}), "");
  EXPECT_EQ(Refusal(EpisodicOptions{}), "");
  EXPECT_EQ(Refusal(LstdqOptions{}), "");
  EXPECT_EQ(Refusal(FiniteDifferenceOptions{}), "");
  EXPECT_EQ(Refusal(DmpFitOptions{}), "");
  EXPECT_EQ(Refusal(ArmReachingOptions{}), "");
  EXPECT_EQ(Refusal(CartPoleExperimentOptions{}), "");
  EXPECT_EQ(Refusal(verify::UnbiasedCheckOptions{}), "");
  EXPECT_EQ(Refusal(verify::RichardsonOptions{}), "");
  EXPECT_EQ(Refusal(verify::RandomLqOptions{}), "");
  EXPECT_EQ(Refusal(verify::RandomMdpOptions{}), "");
  EXPECT_EQ(testing::RefusalOf([] { ReachingLearningOptions{}.Validate(EpisodicMethod::kEnac); }),
            "");
}

TEST(Options, EachStructNamesTheFieldTheRuleAndTheValue) {
  EXPECT_EQ(Refusal(StepRule{.size = 0.0}), "size: must be finite and > 0, got 0");
  EXPECT_EQ(Refusal(NacOptions{.lambda = 2.0}), "lambda: must lie in [0, 1], got 2");
  EXPECT_EQ(Refusal(NacOptions{.window = -1}), "window: must be >= 0, got -1");
  EpisodicOptions episodic;
  episodic.episodes_per_update = 1;
  EXPECT_EQ(Refusal(episodic), "episodes_per_update: must be >= 2, got 1");
  EXPECT_EQ(Refusal(LstdqOptions{.gamma = 0.0}), "gamma: must lie in (0, 1], got 0");
  EXPECT_EQ(Refusal(FiniteDifferenceOptions{.horizon = -1}), "horizon: must be >= 0, got -1");
  EXPECT_EQ(Refusal(DmpFitOptions{.max_iterations = 0}), "max_iterations: must be >= 1, got 0");
  ArmReachingOptions arm;
  arm.runs = 0;
  EXPECT_EQ(Refusal(arm), "runs: must be >= 1, got 0");
  EXPECT_EQ(Refusal(verify::UnbiasedCheckOptions{.batches = 1}), "batches: must be >= 2, got 1");
  EXPECT_EQ(Refusal(verify::RichardsonOptions{.levels = 1}), "levels: must be >= 2, got 1");
  EXPECT_EQ(Refusal(verify::RandomLqOptions{.gamma = 1.0}), "gamma: must lie in (0, 1), got 1");
  EXPECT_EQ(Refusal(verify::RandomMdpOptions{.branching = 0}), "branching: must be >= 1, got 0");
  EXPECT_EQ(
      testing::RefusalOf([] {
        ReachingLearningOptions{.episodes_per_update = 1}.Validate(EpisodicMethod::kReinforce);
      }),
      "episodes_per_update: must be >= 2, got 1");
}

TEST(Options, NestedRefusalsCarryTheMembersName) {
  NacOptions nac;
  nac.step.max_eta_step = -1.0;
  EXPECT_EQ(Refusal(nac), "step.max_eta_step: must be finite and > 0, got -1");
  CartPoleExperimentOptions cart_pole;
  cart_pole.nac = nac;
  EXPECT_EQ(Refusal(cart_pole), "nac.step.max_eta_step: must be finite and > 0, got -1");
  cart_pole = {};
  cart_pole.vanilla_grid = {1.0, -1.0};
  EXPECT_EQ(Refusal(cart_pole), "vanilla_grid[1]: must be finite and > 0, got -1");
  ArmReachingOptions arm;
  arm.method = EpisodicMethod::kReinforce;
  arm.learning.episodes_per_update = 1;
  EXPECT_EQ(Refusal(arm), "learning.episodes_per_update: must be >= 2, got 1");
}

TEST(Options, TheirUsersRefuseThemBeforeAnyWork) {
  EXPECT_EQ(testing::RefusalOf([] { LstdqCritic(3, 3, {.lambda = -0.5}); }),
            "lambda: must lie in [0, 1], got -0.5");
  CartPoleExperimentOptions o;
  o.nac.beta = 1.5;
  EXPECT_EQ(testing::RefusalOf([&] { (void)RunCartPoleExperiment(o); }),
            "nac.beta: must lie in [0, 1], got 1.5");
}

}  // namespace options_test
}  // namespace natgrad::app
