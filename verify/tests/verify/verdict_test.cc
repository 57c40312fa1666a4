// Verdicts with power on a double integrator (2 states, 1 action, γ = 0.9): three realistic
// bugs of REINFORCE fail, correct estimators pass, and a budget too small for δ gives
// "inconclusive", never a pass. (On this system with N = 20 a fixed 200 × 20 check said "ok"
// to all three bugs; here N = 5 and little start noise keep each verdict to about 10⁵
// episodes per batch size, a second or two.)
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <boost/random/uniform_01.hpp>
#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/mean_tests.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/refusal.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace verdict_test {

using testing::DoubleIntegrator;
using testing::HandReinforce;

// δ = 10 % keeps each verdict to a few seconds here; docs/benchmarks.md times δ = 5 %.
VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.seed = SeedFromEnvironment(8);
  return o;
}

TEST(Verdict, CorrectEstimatorsPass) {
  const Problem problem = DoubleIntegrator();
  const VerdictReport hand = VerifyUnbiased(HandReinforce{}, problem, Options());
  EXPECT_EQ(hand.verdict, Verdict::kPass) << hand.Describe();
  const VerdictReport gpomdp = VerifyUnbiased(
      [](const EpisodeBatch& batch) {
        return EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
      },
      problem, Options());
  EXPECT_EQ(gpomdp.verdict, Verdict::kPass) << gpomdp.Describe();
}

TEST(Verdict, RealisticBugsFail) {
  const Problem problem = DoubleIntegrator();
  for (const HandReinforce& bug :
       {HandReinforce{.discount = false}, HandReinforce{.same_sample_mean = true},
        HandReinforce{.score_to_last = false}}) {
    const VerdictReport r = VerifyUnbiased(bug, problem, Options());
    EXPECT_EQ(r.verdict, Verdict::kFail) << r.Describe();
  }
}

TEST(Verdict, OnAFiniteMdpReinforceIsRightAndALongGradientIsNot) {
  // Episodes of N = 10 on support/ten_state_mdp.h's MDP. REINFORCE is noisier here: δ = 25 %
  // keeps the verdict to seconds, and the planted bias, a gradient 50 % too long, is twice that.
  const RandomMdp random = testing::TenStateMdp();
  const Problem problem = Problem::EpisodicMdp(random.mdp, random.policy, 10);
  const auto reinforce = [](const EpisodeBatch& batch) {
    return EstimateReinforce(batch.scored, Baseline::kOptimal).gradient;
  };
  VerdictOptions o = Options();
  o.relative_tolerance = 0.25;
  const VerdictReport good = VerifyUnbiased(reinforce, problem, o);
  EXPECT_EQ(good.verdict, Verdict::kPass) << good.Describe();
  EXPECT_EQ(good.labels.front(), "theta[0]");
  const VerdictReport longer = VerifyUnbiased(
      [&](const EpisodeBatch& batch) { return Eigen::VectorXd(1.5 * reinforce(batch)); }, problem,
      o);
  EXPECT_EQ(longer.verdict, Verdict::kFail) << longer.Describe();
}

TEST(Verdict, TheBiasIntervalCoversTheTrueBias) {
  // REINFORCE 1.5 times too long has the bias 0.5·∇J_N, 2 tolerances at δ = 25 %; the correct
  // one has none. A size's interval holds the true bias with probability ≥ 1 − β = 95 %
  // (anytime-valid in the sequential design), at whatever size the budget stops: of 20 seeds
  // at most 5 may miss at the first size (exact coverage 95 % misses 6 or more with
  // probability 3.3e-4; measured: none missed of 40, the ball about the region is wider than
  // the region). Its power: the long one's interval excludes 0 at 10 seeds or more (measured:
  // 14 sequential, 17 fixed size; an interval that never excluded 0 would cover by default).
  const Problem problem = DoubleIntegrator();
  const BatchEstimator longer = [](const EpisodeBatch& batch) {
    return Eigen::VectorXd(1.5 * HandReinforce{}(batch));
  };
  for (const Stopping stopping : {Stopping::kSequential, Stopping::kFixedSize}) {
    int misses_long = 0, misses_correct = 0, excluded_zero = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      VerdictOptions o = Options();
      o.relative_tolerance = 0.25;
      o.max_episodes = 10'000;  // the interval holds at whatever size the budget leaves
      o.stopping = stopping;
      o.seed = seed;
      for (const bool biased : {true, false}) {
        const VerdictReport r = VerifyUnbiased(biased ? longer : HandReinforce{}, problem, o);
        for (const SizeVerdict& v : r.sizes) {
          EXPECT_LE(v.bias_least, v.bias_estimate) << r.Describe();
          EXPECT_LE(v.bias_estimate, v.bias_bound) << r.Describe();
        }
        const SizeVerdict& first = r.sizes.front();
        ASSERT_GT(first.batches, 0) << r.Describe();
        const double truth = biased ? 2.0 : 0.0;
        const bool missed = truth < first.bias_least || truth > first.bias_bound;
        (biased ? misses_long : misses_correct) += missed;
        excluded_zero += biased && first.bias_least > 0.0;
      }
    }
    const char* design = stopping == Stopping::kSequential ? "sequential" : "fixed size";
    EXPECT_LE(misses_long, 5) << design;
    EXPECT_LE(misses_correct, 5) << design;
    EXPECT_GE(excluded_zero, 10) << design;
  }
}

// A stand-in for MPI's work sharing, for the refusal below: each piece in order, here.
class InOrder : public WorkSharing {
 public:
  std::vector<std::string> All(long long first, long long count, const std::string&,
                               const Piece& piece, Threads) const override {
    std::vector<std::string> results;
    for (long long i = 0; i < count; ++i) results.push_back(piece(first + i));
    return results;
  }
};

TEST(Verdict, ReportsProgressAndStopsAtItsWallClockBudget) {
  const Problem problem = DoubleIntegrator();
  VerdictOptions o = Options();
  std::vector<VerdictProgress> seen;
  o.progress = [&](const VerdictProgress& p) { seen.push_back(p); };
  const VerdictReport r = VerifyUnbiased(HandReinforce{}, problem, o);
  // A call at each look: the batches growing within a size, episodes and seconds never falling,
  // the last call where the report ends; the calls change nothing in the verdict.
  ASSERT_GE(seen.size(), 2u);
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_GE(seen[i].episodes, seen[i - 1].episodes);
    EXPECT_GE(seen[i].seconds, seen[i - 1].seconds);
    if (seen[i].episodes_per_batch == seen[i - 1].episodes_per_batch) {
      EXPECT_GT(seen[i].batches, seen[i - 1].batches);
    }
  }
  EXPECT_EQ(seen.back().episodes, r.episodes);
  EXPECT_EQ(seen.back().batches, r.sizes.back().batches);
  EXPECT_EQ(seen.back().bias_bound, r.sizes.back().bias_bound);
  EXPECT_EQ(VerifyUnbiased(HandReinforce{}, problem, Options()).Describe(), r.Describe());

  // An estimator of a millisecond a batch, which the sample above (≈ 10⁴ batches) would keep
  // for tens of seconds: a budget of 0.2 s ends it undecided within a look's time.
  VerdictOptions timed = Options();
  timed.max_seconds = 0.2;
  const auto start = std::chrono::steady_clock::now();
  const VerdictReport t = VerifyUnbiased(
      [](const EpisodeBatch& batch) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        return HandReinforce{}(batch);
      },
      problem, timed);
  const double took =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(t.verdict, Verdict::kInconclusive) << t.Describe();
  EXPECT_NE(t.reason.find("the wall-clock budget of 0.2 s ran out at 2 episodes per batch"),
            std::string::npos)
      << t.reason;
  ASSERT_EQ(t.sizes.size(), 2u);
  EXPECT_TRUE(t.sizes[0].out_of_time && t.sizes[1].out_of_time);
  EXPECT_EQ(t.sizes[1].planned_batches, -1);
  EXPECT_NE(t.Describe().find("not tested (wall-clock budget)"), std::string::npos);
  EXPECT_LT(took, 10.0);

  timed.max_seconds = -1.0;
  EXPECT_EQ(testing::RefusalOf([&] { (void)VerifyUnbiased(HandReinforce{}, problem, timed); }),
            "max_seconds: must be finite and >= 0 (0: no wall-clock budget), got -1");
  const InOrder sharing;
  timed.max_seconds = 1.0;
  timed.work_sharing = &sharing;
  EXPECT_NE(testing::RefusalOf([&] {
              (void)VerifyUnbiased(HandReinforce{}, problem, timed);
            }).find("max_seconds: a wall-clock budget needs work_sharing = null"),
            std::string::npos);
}

TEST(Verdict, ABudgetTooSmallForTheToleranceIsInconclusiveNeverPass) {
  // 2 000 episodes: with the control variates (90 % of the variance removed at 2 per batch)
  // a pass needs ≈ 9 000, without them ≈ 1.6·10⁵.
  VerdictOptions o = Options();
  o.max_episodes = 2'000;
  const VerdictReport r = VerifyUnbiased(HandReinforce{}, DoubleIntegrator(), o);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive) << r.Describe();
  EXPECT_NE(r.reason.find("would be needed"), std::string::npos) << r.reason;
  EXPECT_LE(r.episodes, o.max_episodes);
  // The total is every open size's batches needed times its batch size.
  long long needed = 0;
  for (const SizeVerdict& v : r.sizes) {
    if (v.verdict == Verdict::kInconclusive && v.planned_batches >= 0) {
      needed += v.planned_batches * v.episodes_per_batch;
    }
  }
  EXPECT_NE(
      r.reason.find("the open sizes together need about " + std::to_string(needed) + " episodes"),
      std::string::npos)
      << r.reason;
}

TEST(Verdict, ARelationOnlyThePilotSawIsInconclusiveNotAnError) {
  // x_1 = x_0 except after an event of probability 1e-3 per batch, which 200 pilot batches miss
  // with probability 0.82 (at this seed they do) and the tested batches do not.
  const BatchDraw draw = [](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    const double x0 = 1.0 + StandardNormalVector(1, engine)(0);
    const bool rare = boost::random::uniform_01<double>()(engine) < 1e-3;
    return Eigen::Vector2d(x0, rare ? x0 + 1.0 : x0).eval();
  };
  VerdictOptions o;
  o.batch_sizes = {1};
  o.seed = 3;
  const VerdictReport r = VerifyMean(draw, Eigen::Vector2d(1.0, 1.0), {"x0", "x1"}, o);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive) << r.Describe();
  EXPECT_EQ(r.sizes[0].pilot_missed, "x1");
  EXPECT_NE(r.reason.find("the pilot did not see the estimate's variation"), std::string::npos)
      << r.reason;
}

TEST(Verdict, PerEntryTolerancesHoldThroughRelations) {
  // x_1 = 1 − x_0 in every batch, tolerances 0.1 and 0.05: x_0 is tested at 0.05 (x_1's
  // tolerance through the relation, λ = 0.05/0.1). A bias of 0.05 in x_0 — half its own
  // tolerance, all of x_1's — must pass at most at β = 0.05: ≤ 8 of 40 seeds
  // (P(Binomial(40, 0.05) > 8) = 1e-4); tested at x_0's own 0.1 it would pass most of them.
  // Without bias the estimate passes.
  const auto draw_with = [](double bias) -> BatchDraw {
    return [bias](RandomSeed first, int) {
      RandomEngine engine = first.Engine();
      const double x0 = 0.5 + bias + 0.2 * StandardNormalVector(1, engine)(0);
      return Eigen::Vector2d(x0, 1.0 - x0).eval();
    };
  };
  VerdictOptions o;
  o.batch_sizes = {1};
  o.absolute_tolerance = Eigen::Vector2d(0.1, 0.05);
  o.seed = 4;
  const VerdictReport right = VerifyMean(draw_with(0.0), Eigen::Vector2d(0.5, 0.5), {}, o);
  EXPECT_EQ(right.verdict, Verdict::kPass) << right.Describe();
  const RepeatedVerdicts biased = RepeatVerdict(
      [&](std::uint64_t seed) {
        VerdictOptions at = o;
        at.seed = seed;
        return VerifyMean(draw_with(0.05), Eigen::Vector2d(0.5, 0.5), {}, at).verdict;
      },
      1, 40);
  EXPECT_LE(biased.Count(Verdict::kPass), 8);
}

TEST(Verdict, ADirectionAlmostWithoutVarianceIsInconclusiveNotAnError) {
  // x_1 = x_0 + 1e-7·z: independent in the pilot (its QR pivot is 1e-7 of the largest, above
  // the 1e-9 of a relation), but Cov's condition number is about 2e14, past the 1e12 that T²
  // inverts to accuracy. A softmax network's scores along a nearly redundant unit do this.
  const BatchDraw draw = [](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    const Eigen::VectorXd z = StandardNormalVector(2, engine);
    return Eigen::Vector2d(1.0 + z(0), 1.0 + z(0) + 1e-7 * z(1)).eval();
  };
  VerdictOptions o;
  o.batch_sizes = {1};
  const VerdictReport r = VerifyMean(draw, Eigen::Vector2d(1.0, 1.0), {"x0", "x1"}, o);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive) << r.Describe();
  EXPECT_GT(r.sizes[0].untestable_condition, 1e12);
  EXPECT_NE(r.reason.find("which T² cannot invert"), std::string::npos) << r.reason;
}

TEST(Verdict, AnEstimateThatNeverVariesFailsOffItsTargetAndIsInconclusiveOnIt) {
  // Off the target by 0.2 in [1]: an estimator with the target's mean would deviate in fewer
  // than ln(1/α)/200 of its batches, by more than 0.2·200/ln(1/α) each time. α = 1e-4 over two
  // sizes: ln(2e4) = 9.90, a bound of 4.04.
  const BatchDraw constant = [](RandomSeed, int) { return Eigen::Vector2d(1.0, 2.0).eval(); };
  const VerdictReport r = VerifyMean(constant, Eigen::Vector2d(1.0, 2.2), {}, VerdictOptions{});
  EXPECT_EQ(r.verdict, Verdict::kFail) << r.Describe();
  ASSERT_EQ(r.sizes.size(), 1u);  // the first size settles it
  EXPECT_NEAR(r.sizes[0].constant_gap, 0.2 / std::sqrt(5.84), 1e-12);
  EXPECT_EQ(r.sizes[0].broken_relation, "[1]");
  EXPECT_NEAR(r.sizes[0].relation_gap, 0.2, 1e-12);
  EXPECT_NEAR(r.sizes[0].rare_deviation_bound, 0.2 * 200 / std::log(2e4), 1e-9);
  EXPECT_NE(r.reason.find("entry [1] was constant in all 200 pilot batches"), std::string::npos)
      << r.reason;
  EXPECT_EQ(r.sizes[0].p_value, 1e-4 / 2);  // the level the rare-deviation bound holds at
  // At its target, a constant is no evidence either way.
  const VerdictReport at = VerifyMean(constant, Eigen::Vector2d(1.0, 2.0), {}, VerdictOptions{});
  EXPECT_EQ(at.verdict, Verdict::kInconclusive) << at.Describe();
  EXPECT_NE(at.reason.find("equal to its target"), std::string::npos) << at.reason;
  // The same constant with round-off spread, as a regression whose value is fixed returns it.
  const BatchDraw rounded = [](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    return Eigen::Vector2d(1.0 + 1e-15 * StandardNormalVector(1, engine)(0), 2.0).eval();
  };
  const VerdictReport r2 = VerifyMean(rounded, Eigen::Vector2d(1.0, 2.2), {}, VerdictOptions{});
  EXPECT_EQ(r2.verdict, Verdict::kFail) << r2.Describe();
  EXPECT_NEAR(r2.sizes[0].constant_gap, 0.2 / std::sqrt(5.84), 1e-12);
}

TEST(Verdict, AFailFarPastDoublePrecisionPrintsItsPValueAsABound) {
  // 10⁴ standard errors off: the anytime-valid p-value underflows; the report says "≤ 2.2e-308",
  // never "0", in its reason and its description.
  const BatchDraw far = [](RandomSeed first, int) {
    RandomEngine engine = first.Engine();
    return (Eigen::Vector2d(1e4, 0.0) + StandardNormalVector(2, engine)).eval();
  };
  const VerdictReport r = VerifyMean(far, Eigen::Vector2d(1.0, 2.0), {}, VerdictOptions{});
  EXPECT_EQ(r.verdict, Verdict::kFail);
  EXPECT_EQ(r.sizes[0].p_value, kLeastPValue);
  EXPECT_NE(r.reason.find("p-value ≤ 2.2e-308 <"), std::string::npos) << r.reason;
  EXPECT_NE(r.Describe().find("anytime p-value ≤ 2.2e-308 (alpha"), std::string::npos)
      << r.Describe();
  EXPECT_EQ(r.Describe().find("p-value 0"), std::string::npos) << r.Describe();
}

TEST(Verdict, OneSeedReplaysTheSameReport) {
  VerdictOptions o = Options();
  o.max_episodes = 100'000;
  const Problem problem = DoubleIntegrator();
  EXPECT_EQ(VerifyUnbiased(HandReinforce{}, problem, o).Describe(),
            VerifyUnbiased(HandReinforce{}, problem, o).Describe());
}

TEST(Verdict, APlanPastAnyBudgetIsCutNotWrappedRound) {
  // δ = 1e-12 needs ~1e26 batches: as a long long that would wrap round to a small plan.
  VerdictOptions o = Options();
  o.relative_tolerance = 1e-12;
  o.max_episodes = 20'000;
  const VerdictReport r = VerifyUnbiased(HandReinforce{}, DoubleIntegrator(), o);
  EXPECT_EQ(r.verdict, Verdict::kInconclusive) << r.Describe();
  ASSERT_EQ(r.sizes.size(), 2u);
  for (const SizeVerdict& v : r.sizes) EXPECT_EQ(v.planned_batches, kMostEpisodes) << r.Describe();
}

TEST(Verdict, MessagesNameTheOptionOrTheEntry) {
  const Problem problem = DoubleIntegrator();
  VerdictOptions o = Options();
  o.false_pass_rate = 1.5;
  EXPECT_EQ(testing::RefusalOf([&] { (void)VerifyUnbiased(HandReinforce{}, problem, o); }),
            "false_pass_rate: must lie in [1e-15, 1), got 1.5");
  // Past the stated ranges the quantiles overflow (1 − β rounds to 1) or the plan allocates
  // beyond memory: refused by name, not an internal error.
  o = Options();
  o.false_failure_rate = 1e-200;
  EXPECT_EQ(testing::RefusalOf([&] { (void)VerifyUnbiased(HandReinforce{}, problem, o); }),
            "false_failure_rate: must lie in [1e-15, 1), got 1e-200");
  o = Options();
  o.max_episodes = std::numeric_limits<long long>::max();
  EXPECT_EQ(testing::RefusalOf([&] { (void)VerifyUnbiased(HandReinforce{}, problem, o); }),
            "max_episodes: must lie in [1, 1e12], got 9223372036854775807");
  const auto nan_in_eta = [](const EpisodeBatch& batch) {
    Eigen::VectorXd g = HandReinforce{}(batch);
    g(2) = std::nan("");
    return g;
  };
  EXPECT_EQ(testing::RefusalOf([&] { (void)VerifyUnbiased(nan_in_eta, problem, Options()); }),
            "batch 0 of 2 episodes: entry eta[0] = nan is not finite");
}

}  // namespace verdict_test
}  // namespace natgrad::verify
