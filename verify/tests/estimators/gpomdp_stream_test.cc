// GPOMDP on one continuing stream: its arithmetic by hand, and consistency verdicts
// (VerifyLimit: the Richardson pair cancels the O(1/T) start-up bias) against the average-cost
// reference's ∇_βη, with the negative control of the unbiased gradient ∇η, which the trace's
// discount misses by more than the tolerance. Footnote 2's MDP is run as Baxter et al. ran it,
// the reward realised at the state a step arrives at. Each verdict's false-failure rate is 1e-4.
#include "natgrad/estimators/gpomdp_stream.h"

#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/model/baxter_three_state.h"
#include "natgrad/reference/average_cost_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verdict.h"
#include "support/refusal.h"

namespace natgrad {
namespace gpomdp_stream_test {

using verify::Verdict;
using verify::VerdictReport;

// The cost a step reports: c(s, a), or a realisation of it.
using StepCost = std::function<double(const MdpTransition&)>;

// Δ_n of one stream of n steps from s_0 ~ p(s_0).
Eigen::VectorXd StreamGradient(const FiniteMdp& mdp, const GibbsPolicy& policy, double beta,
                               const StepCost& cost, RandomSeed seed, int steps) {
  const MdpSampler sampler(mdp, policy);
  RandomEngine engine = seed.Engine();
  GpomdpStream gpomdp(policy.ParameterCount(), beta);
  Eigen::Index s = sampler.StartState(engine);
  for (int t = 0; t < steps; ++t) {
    const MdpTransition step = sampler.Step(s, engine);
    gpomdp.Update(policy.Score(s, step.action), cost(step));
    s = step.next_state;
  }
  return gpomdp.Gradient();
}

// δ: 25 % of the target's norm, within the default budget of 4·10⁶ transitions at β ≤ 0.8.
constexpr double kTolerance = 0.25;

verify::VerdictOptions Options(int steps) {
  verify::VerdictOptions o;
  o.relative_tolerance = kTolerance;
  o.batch_sizes = {steps};
  o.seed = verify::SeedFromEnvironment(31);
  return o;
}

VerdictReport Verdict(const FiniteMdp& mdp, const GibbsPolicy& policy, double beta,
                      const StepCost& cost, const Eigen::VectorXd& limit, int steps) {
  return verify::VerifyLimit(
      [&](RandomSeed first, int n) { return StreamGradient(mdp, policy, beta, cost, first, n); },
      limit, {}, Options(steps));
}

TEST(GpomdpStream, AveragesTheCostWeightedTrace) {
  GpomdpStream gpomdp(1, 0.5);
  for (double score : {1.0, 2.0, 3.0}) gpomdp.Update(Eigen::VectorXd::Constant(1, score), 2.0);
  // z = 1, 2.5, 4.25: Δ = 2·(1 + 2.5 + 4.25)/3.
  EXPECT_DOUBLE_EQ(gpomdp.Gradient()(0), 2.0 * 7.75 / 3.0);
  EXPECT_EQ(gpomdp.steps(), 3);
  EXPECT_EQ(testing::RefusalOf([] { GpomdpStream(1, 1.0); }),
            "GPOMDP's eligibility discount beta must lie in [0, 1), got 1");
  EXPECT_EQ(testing::RefusalOf([] { (void)GpomdpStream(2, 0.5).Gradient(); }),
            "GPOMDP has no steps to average");
}

TEST(GpomdpStream, ConvergesToTheDiscountedTraceGradientNotToTheGradient) {
  RandomEngine engine = RandomStream(32, 0);
  const verify::RandomMdp r = verify::DrawRandomMdp(
      {.states = 8, .actions = 3, .features = 3, .branching = 3, .gamma = 0.9}, engine);
  const reference::AverageCostMdpReference ref(r.mdp, r.policy);
  constexpr double kBeta = 0.2;
  const Eigen::VectorXd biased = ref.DiscountedTraceGradient(kBeta);
  // The control has room to fail: the two targets differ by more than twice δ.
  ASSERT_GT((biased - ref.Gradient()).norm(), 2.0 * kTolerance * biased.norm())
      << (biased - ref.Gradient()).norm() / biased.norm();
  const StepCost expected = [](const MdpTransition& t) { return t.cost; };
  const VerdictReport right = Verdict(r.mdp, r.policy, kBeta, expected, biased, 400);
  EXPECT_EQ(right.verdict, Verdict::kPass) << right.Describe();
  const VerdictReport wrong = Verdict(r.mdp, r.policy, kBeta, expected, ref.Gradient(), 400);
  EXPECT_EQ(wrong.verdict, Verdict::kFail) << wrong.Describe();
}

TEST(GpomdpStream, FootnoteTwosMdpWithTheRewardOfTheStateArrivedAt) {
  const FiniteMdp mdp = BaxterThreeStateMdp();
  const GibbsPolicy policy = BaxterThreeStatePolicy(Eigen::Vector2d::Zero());
  const Eigen::Vector3d reward = BaxterThreeStateRewards();
  const StepCost arrival = [&](const MdpTransition& t) { return -reward(t.next_state); };
  constexpr double kBeta = 0.8;
  const reference::AverageCostMdpReference ref(mdp, policy);
  const VerdictReport v =
      Verdict(mdp, policy, kBeta, arrival, ref.DiscountedTraceGradient(kBeta), 400);
  EXPECT_EQ(v.verdict, Verdict::kPass) << v.Describe();
}

}  // namespace gpomdp_stream_test
}  // namespace natgrad
