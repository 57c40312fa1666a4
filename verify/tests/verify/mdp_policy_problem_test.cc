// Verdicts on a finite MDP in the user's own policy: natgrad's Gibbs policy tabulated
// (TabularMdpPolicy) draws the same episodes and gives the same verdicts at the same seeds as
// the Gibbs policy itself; a policy of the user's own class (a one-hidden-layer network,
// support/neural_mdp_policy.h) gets REINFORCE and GPOMDP passed and a 50 % longer estimate
// failed, episodic and discounted. (natgrad's REINFORCE with its per-entry baseline is not
// among them: at 2 episodes a batch the softmax's relations among its entries hold in exact
// arithmetic, but its leave-one-out baseline, a difference of sums, breaks them by round-off
// in batches where one episode's score entry is far below the other's, and the verdict is
// inconclusive, saying so.) On episodes that end at terminal states (the ten-state MDP with
// states 8 and 9 terminal; most episodes end before N + 1) natgrad's REINFORCE and GPOMDP
// with their optimal baselines pass, episodic and discounted. Negative control: a GPOMDP that
// lets an ended episode drop out of the per-step baseline term fails — past its end the
// episode's frozen score sum still meets −b_t, and without it E[ψ_t 1{t < T}]b_t ≠ 0 (whether
// the episode is still running depends on its actions). Verdicts at δ = 25 % (false-failure
// rate 1e-4 each, as the other verdict tests).
#include <algorithm>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/tabular_mdp_policy.h"
#include "natgrad/verify/problem.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/matrix_expect.h"
#include "support/neural_mdp_policy.h"
#include "support/refusal.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace mdp_policy_problem_test {

using testing::RefusalOf;

// ∇π/π after π∇log π (two roundings an entry), then the same sums: targets to round-off.
constexpr double kRoundOff = 1e-12;

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.25;
  o.seed = SeedFromEnvironment(14);
  return o;
}

Eigen::VectorXd Reinforce(const EpisodeBatch& batch) {
  return EstimateReinforce(batch.scored, Baseline::kOptimal).gradient;
}
Eigen::VectorXd PlainReinforce(const EpisodeBatch& batch) {
  return EstimateReinforce(batch.scored, Baseline::kNone).gradient;
}
Eigen::VectorXd Gpomdp(const EpisodeBatch& batch) {
  return EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
}
Eigen::VectorXd LongerGpomdp(const EpisodeBatch& batch) { return 1.5 * Gpomdp(batch); }

// GPOMDP summed over the running episodes only: at step t an ended episode's ψ_t is taken as 0
// (it neither sets nor meets the baseline b_t). Each step is a one-step REINFORCE of ψ_t and
// γ^t c_t, whose leave-one-out baseline is GPOMDP's b_t.
Eigen::VectorXd GpomdpOfTheRunningEpisodes(const EpisodeBatch& batch) {
  Eigen::Index steps = 0;
  for (const EpisodeScores& e : batch.scored) steps = std::max(steps, e.scores.cols());
  const Eigen::Index d = batch.scored.front().scores.rows();
  std::vector<Eigen::VectorXd> psi(batch.scored.size(), Eigen::VectorXd::Zero(d));
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d);
  for (Eigen::Index t = 0; t < steps; ++t) {
    std::vector<EpisodeScores> step;
    for (std::size_t e = 0; e < batch.scored.size(); ++e) {
      const EpisodeScores& episode = batch.scored[e];
      const bool running = t < episode.scores.cols();
      if (running) psi[e] += episode.scores.col(t);
      step.push_back({running ? Eigen::MatrixXd(psi[e]) : Eigen::MatrixXd::Zero(d, 1),
                      Eigen::VectorXd::Constant(1, running ? episode.discounted_costs(t) : 0.0),
                      {}});
    }
    gradient += EstimateReinforce(step, Baseline::kOptimal).gradient;
  }
  return gradient;
}

Problem TabulatedProblem(const RandomMdp& r) {
  return Problem::EpisodicMdp(r.mdp, std::make_shared<TabularMdpPolicy>(Tabulate(r.policy)), 10);
}

TEST(MdpPolicyProblem, AGibbsPolicyTabulatedDrawsTheSameEpisodesAndHasTheSameTargets) {
  const RandomMdp r = testing::TenStateMdp();
  const Problem gibbs = Problem::EpisodicMdp(r.mdp, r.policy, 10);
  const Problem table = TabulatedProblem(r);
  const EpisodeBatch a = gibbs.Sample({3, 40}, 3), b = table.Sample({3, 40}, 3);
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_EQ(a.episodes[e].states, b.episodes[e].states);
    EXPECT_EQ(a.episodes[e].actions, b.episodes[e].actions);
    EXPECT_MATRICES_NEAR(b.scored[e].scores, a.scored[e].scores, kRoundOff);
  }
  EXPECT_MATRICES_NEAR(table.targets().gradient, gibbs.targets().gradient, kRoundOff);
  EXPECT_MATRICES_NEAR(table.targets().fisher, gibbs.targets().fisher, kRoundOff);
  EXPECT_EQ(table.labels(), gibbs.labels());
  EXPECT_EQ(RefusalOf([&] { (void)Problem::EpisodicMdp(r.mdp, nullptr, 10); }),
            "a finite-MDP problem needs a policy, got null");
}

TEST(MdpPolicyProblem, AGibbsPolicyTabulatedGetsTheSameVerdicts) {
  const RandomMdp r = testing::TenStateMdp();
  const Problem gibbs = Problem::EpisodicMdp(r.mdp, r.policy, 10);
  const Problem table = TabulatedProblem(r);
  for (const BatchEstimator& estimator : {BatchEstimator(&Reinforce), BatchEstimator(&Gpomdp)}) {
    const VerdictReport x = VerifyUnbiased(estimator, gibbs, Options());
    const VerdictReport y = VerifyUnbiased(estimator, table, Options());
    EXPECT_EQ(x.verdict, Verdict::kPass) << x.Describe();
    EXPECT_EQ(y.verdict, x.verdict) << y.Describe();
    EXPECT_EQ(y.episodes, x.episodes);
  }
}

TEST(MdpPolicyProblem, ANeuralPolicysEstimatorsAreJudgedAgainstItsExactGradient) {
  // Provenance: the ten-state MDP, episodic (N = 10) and at γ = 0.6 discounted (N = 20, where
  // the truncation's shift is below 1 % of δ, as in problem_test); the network has 2 features
  // and 2 hidden units (15 parameters; the softmax makes 3 of GPOMDP's entries exact
  // functions of the others, which the verdicts check as relations).
  const auto policy =
      std::make_shared<testing::NeuralMdpPolicy>(testing::SmallNeuralMdpPolicy(10, 2, 2, 3));
  for (const Problem& problem :
       {Problem::EpisodicMdp(testing::TenStateMdp().mdp, policy, 10),
        Problem::DiscountedMdp(testing::TenStateMdp(0.6).mdp, policy, 20)}) {
    EXPECT_EQ(problem.labels().size(), 15U);
    for (const BatchEstimator& estimator :
         {BatchEstimator(&PlainReinforce), BatchEstimator(&Gpomdp)}) {
      const VerdictReport good = VerifyUnbiased(estimator, problem, Options());
      EXPECT_EQ(good.verdict, Verdict::kPass) << good.Describe();
    }
    const VerdictReport longer = VerifyUnbiased(&LongerGpomdp, problem, Options());
    EXPECT_EQ(longer.verdict, Verdict::kFail) << longer.Describe();
  }
}

TEST(TerminalStates, EstimatorsOnEpisodesThatEndEarlyAreJudgedAgainstTheExactGradient) {
  for (const Problem& problem : {Problem::EpisodicMdp(testing::TenStateMdp(0.9, 2).mdp,
                                                      testing::TenStateMdp(0.9, 2).policy, 10),
                                 Problem::DiscountedMdp(testing::TenStateMdp(0.6, 2).mdp,
                                                        testing::TenStateMdp(0.6, 2).policy, 20)}) {
    for (const BatchEstimator& estimator : {BatchEstimator(&Reinforce), BatchEstimator(&Gpomdp)}) {
      const VerdictReport report = VerifyUnbiased(estimator, problem, Options());
      EXPECT_EQ(report.verdict, Verdict::kPass) << report.Describe();
    }
  }
}

TEST(TerminalStates, AGpomdpWhoseEndedEpisodesLeaveTheBaselineTermFails) {
  const verify::RandomMdp r = testing::TenStateMdp(0.9, 2);
  const Problem problem = Problem::EpisodicMdp(r.mdp, r.policy, 10);
  const VerdictReport report = VerifyUnbiased(&GpomdpOfTheRunningEpisodes, problem, Options());
  EXPECT_EQ(report.verdict, Verdict::kFail) << report.Describe();
}

}  // namespace mdp_policy_problem_test
}  // namespace natgrad::verify
