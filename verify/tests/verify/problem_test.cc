// The harness's Problem families: their samplers draw exactly the library's episodes (bit for
// bit, so a verdict's seed replays the library's own runs), their targets are the references'
// closed forms, a truncation too short for the tolerance is refused, and each family gives
// verdicts through the one seam: GPOMDP passes, a gradient 50 % too long fails. Verdicts at
// δ = 25 % (their false-failure rate 1e-4 each, kept apart from the p-value tests' budget as
// the verdict tests are, docs/verification.md).
#include "natgrad/verify/problem.h"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/reaching_problem.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace problem_test {

using testing::DoubleIntegratorPolicy;
using testing::DoubleIntegratorSystem;
using testing::TenStateMdp;

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.25;
  o.seed = SeedFromEnvironment(12);
  return o;
}

Eigen::VectorXd Gpomdp(const EpisodeBatch& batch) {
  return EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
}

// GPOMDP must pass and the same estimate 50 % too long must fail (twice δ).
void ExpectVerdicts(const Problem& problem, const VerdictOptions& o) {
  const VerdictReport good = VerifyUnbiased(&Gpomdp, problem, o);
  EXPECT_EQ(good.verdict, Verdict::kPass) << problem.description() << "\n" << good.Describe();
  const VerdictReport longer = VerifyUnbiased(
      [](const EpisodeBatch& b) { return Eigen::VectorXd(1.5 * Gpomdp(b)); }, problem, o);
  EXPECT_EQ(longer.verdict, Verdict::kFail) << problem.description() << "\n" << longer.Describe();
}

TEST(Problem, LqBatchesAreTheEpisodeSamplersEpisodesScored) {
  const Problem problem = testing::DoubleIntegrator();
  const EpisodeBatch batch = problem.Sample({3, 40}, 2);
  const EpisodeSampler sampler(DoubleIntegratorSystem(), DoubleIntegratorPolicy());
  for (int e = 0; e < 2; ++e) {
    RandomEngine engine = RandomStream(3, 40 + static_cast<std::uint64_t>(e));
    const Episode expected = sampler.Sample(5, engine);
    const Episode& got = batch.episodes[static_cast<std::size_t>(e)];
    EXPECT_EQ(got.costs, expected.costs);
    EXPECT_EQ(got.states.back(), expected.states.back());
    const EpisodeScores scored = ScoreEpisode(expected, DoubleIntegratorPolicy(), 0.9);
    EXPECT_EQ(batch.scored[static_cast<std::size_t>(e)].scores, scored.scores);
  }
  EXPECT_EQ(batch.gamma, 0.9);
  ASSERT_NE(batch.policy, nullptr);
  EXPECT_EQ(batch.policy->K(), DoubleIntegratorPolicy().K());
}

TEST(Problem, MdpBatchesAreTheMdpSamplersEpisodesWithTheirStatesAndActions) {
  const RandomMdp r = TenStateMdp();
  const Problem problem = Problem::EpisodicMdp(r.mdp, r.policy, 7);
  const EpisodeBatch batch = problem.Sample({5, 100}, 3);
  const MdpSampler sampler(r.mdp, r.policy);
  for (std::size_t e = 0; e < 3; ++e) {
    RandomEngine engine = RandomStream(5, 100 + e);
    const EpisodeScores expected = sampler.SampleEpisode(7, r.mdp.gamma(), engine);
    EXPECT_EQ(batch.scored[e].scores, expected.scores);
    EXPECT_EQ(batch.scored[e].discounted_costs, expected.discounted_costs);
    const Episode& raw = batch.episodes[e];
    ASSERT_EQ(raw.states.size(), 9u);
    for (std::size_t t = 0; t < 8; ++t) {
      const auto s = static_cast<Eigen::Index>(raw.states[t](0));
      const auto a = static_cast<Eigen::Index>(raw.actions[t](0));
      EXPECT_EQ(Eigen::VectorXd(batch.scored[e].scores.col(static_cast<Eigen::Index>(t))),
                r.policy.Score(s, a));
      EXPECT_EQ(raw.costs[t], r.mdp.costs()(s, a));
    }
  }
  EXPECT_EQ(batch.policy, nullptr);
}

TEST(Problem, TargetsAreTheReferencesClosedForms) {
  const reference::DiscountedLqReference infinite(DoubleIntegratorSystem(),
                                                  DoubleIntegratorPolicy());
  const reference::FiniteHorizonLqReference finite(DoubleIntegratorSystem(),
                                                   DoubleIntegratorPolicy(), 30);
  const Problem p = Problem::DiscountedLq(DoubleIntegratorSystem(), DoubleIntegratorPolicy(), 30);
  EXPECT_EQ(p.targets().gradient, infinite.Gradient());
  EXPECT_EQ(p.targets().fisher, infinite.Fisher());
  EXPECT_EQ(p.targets().natural_gradient, infinite.NaturalGradient());
  EXPECT_EQ(p.targets().episodic_nac_limit, finite.EpisodicNacLimit());
  EXPECT_EQ(p.targets().truncation_bias, finite.Gradient() - infinite.Gradient());
  EXPECT_EQ(p.labels(), (std::vector<std::string>{"K[0][0]", "K[0][1]", "eta[0]"}));
  const Problem q =
      Problem::FiniteHorizonLq(DoubleIntegratorSystem(), DoubleIntegratorPolicy(), 30);
  EXPECT_EQ(q.targets().gradient, finite.Gradient());
  EXPECT_EQ(q.targets().truncation_bias, Eigen::VectorXd::Zero(3));
}

TEST(Problem, ATruncationTooShortForTheToleranceIsRefused) {
  const Problem short_episodes =
      Problem::DiscountedLq(DoubleIntegratorSystem(), DoubleIntegratorPolicy(), 5);
  const std::string error =
      testing::RefusalOf([&] { (void)VerifyUnbiased(&Gpomdp, short_episodes, Options()); });
  EXPECT_NE(error.find("the truncation shifts ∇J_N from ∇J by"), std::string::npos) << error;
  EXPECT_NE(error.find("lengthen the episodes"), std::string::npos) << error;
}

TEST(Problem, ABadProblemIsRefusedWithItsRule) {
  EXPECT_THROW((void)Problem::EpisodicMdp(TenStateMdp().mdp, TenStateMdp().policy, -1),
               std::invalid_argument);
  const std::string error = testing::RefusalOf([] {
    (void)Problem("p", {"a"},
                  {.gradient = Eigen::Vector2d(1, 2),
                   .fisher = {},
                   .natural_gradient = {},
                   .episodic_nac_limit = {},
                   .truncation_bias = {}},
                  [](RandomSeed, int) { return EpisodeBatch{}; });
  });
  EXPECT_NE(error.find("one entry per parameter"), std::string::npos) << error;
}

// Every family gives verdicts through the one seam. The infinite-horizon families use γ = 0.6,
// where 20 steps bring the truncation's shift below 1 % of δ.
TEST(Problem, FiniteHorizonLqVerdicts) { ExpectVerdicts(testing::DoubleIntegrator(), Options()); }

TEST(Problem, DiscountedLqVerdicts) {
  ExpectVerdicts(Problem::DiscountedLq(DoubleIntegratorSystem(0.6), DoubleIntegratorPolicy(), 20),
                 Options());
}

TEST(Problem, EpisodicMdpVerdicts) {
  const RandomMdp r = TenStateMdp();
  ExpectVerdicts(Problem::EpisodicMdp(r.mdp, r.policy, 10), Options());
}

TEST(Problem, DiscountedMdpVerdicts) {
  const RandomMdp r = TenStateMdp(0.6);
  ExpectVerdicts(Problem::DiscountedMdp(r.mdp, r.policy, 20), Options());
}

TEST(Problem, TheReachingTaskGivesVerdictsAgainstItsClosedForm) {
  const ReachingTask task = UnitReach();
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w = 0.5 * ref.Minimiser();
  const Problem problem = ReachingProblem(task, w);
  EXPECT_EQ(problem.targets().gradient, ref.Gradient(w));
  EXPECT_EQ(problem.targets().episodic_nac_limit, ref.NaturalGradient(w));
  EXPECT_EQ(problem.labels().back(), "w[9]");
  ExpectVerdicts(problem, Options());
}

}  // namespace problem_test
}  // namespace natgrad::verify
