// The MPI work sharing, run under mpirun with 1, 2 and 3 ranks (label `mpi`): every rank gets
// every piece's bytes in index order, each piece computed once, so the cart-pole experiment
// shared over the ranks is the single process's, bit for bit; an error on one rank reaches
// every rank as the same exception, naming the lowest failing piece and its rank.
#include "natgrad/mpi/mpi_work_sharing.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/experiments/cart_pole_experiment.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/learners/summary_bytes.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/mpi_world.h"

namespace natgrad::mpi {
namespace mpi_work_sharing_test {

using testing::Rank;
using testing::Size;

// Bytes that depend on i alone, of lengths 0 … 12 (NULs included).
std::string Piece(long long i) {
  std::string bytes;
  for (long long k = 0; k < i % 13; ++k) bytes += static_cast<char>((i * 31 + k * 7) % 256);
  return bytes;
}

constexpr WorkSharing::Threads kBoth[] = {WorkSharing::Threads::kThreads,
                                          WorkSharing::Threads::kInOrder};

TEST(MpiWorkSharing, EveryRankGetsEveryPieceInIndexOrder) {
  // Fewer pieces than ranks, a few, many; from index 0 and from a later one (a verdict's
  // rounds of batches); on the rank's threads and in order.
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  EXPECT_EQ(sharing.size(), Size());
  for (const WorkSharing::Threads threads : kBoth) {
    for (const long long first : {0LL, 7LL}) {
      for (const long long count : {0LL, 1LL, 2LL, 5LL, 17LL, 300LL}) {
        const std::vector<std::string> results = sharing.All(first, count, "piece", Piece, threads);
        ASSERT_EQ(results.size(), static_cast<std::size_t>(count));
        for (long long i = 0; i < count; ++i) {
          EXPECT_EQ(results[i], Piece(first + i)) << first << " + " << i << " of " << count;
        }
      }
    }
  }
}

TEST(MpiWorkSharing, EachPieceIsComputedOnceOnRankIModK) {
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  for (const WorkSharing::Threads threads : kBoth) {
    std::atomic<long long> mine{0};
    const std::vector<std::string> owners = sharing.All(
        5, 23, "piece",
        [&](long long) {
          ++mine;
          return std::to_string(Rank());
        },
        threads);
    long long computed = mine, total = 0;
    MPI_Allreduce(&computed, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(total, 23);
    for (long long i = 0; i < 23; ++i) EXPECT_EQ(owners[i], std::to_string((5 + i) % Size())) << i;
  }
}

TEST(MpiWorkSharing, InOrderCallsARanksPiecesOneAfterAnotherInIndexOrder) {
  // What a verdict's estimator, the caller's code, may rely on: never two calls at once.
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  std::atomic<int> running{0}, most{0};
  std::vector<long long> called;
  (void)sharing.All(
      3, 40, "batch",
      [&](long long i) {
        most = std::max(most.load(), ++running);
        called.push_back(i);
        --running;
        return Piece(i);
      },
      WorkSharing::Threads::kInOrder);
  EXPECT_EQ(most.load(), 1);
  EXPECT_TRUE(std::is_sorted(called.begin(), called.end()));
}

void ExpectSameRuns(const std::vector<LearnerSummary>& a, const std::vector<LearnerSummary>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(SummaryBytes(a[i]), SummaryBytes(b[i])) << "policy " << i;
  }
}

TEST(MpiWorkSharing, TheCartPoleExperimentIsTheSingleProcessOneBitForBit) {
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  for (const app::CartPoleMethod method :
       {app::CartPoleMethod::kNac, app::CartPoleMethod::kVanilla}) {
    app::CartPoleExperimentOptions o;
    o.method = method;
    o.policies = 5;
    o.minutes = 0.5;
    o.paired_baselines = method == app::CartPoleMethod::kNac;
    o.vanilla_grid = {0.1, 1.0};
    const app::CartPoleExperiment alone = app::RunCartPoleExperiment(o);
    o.work_sharing = &sharing;
    const app::CartPoleExperiment shared = app::RunCartPoleExperiment(o);
    ExpectSameRuns(alone.runs, shared.runs);
    ExpectSameRuns(alone.paired_vanilla, shared.paired_vanilla);
    ExpectSameRuns(alone.paired_natural, shared.paired_natural);
    EXPECT_EQ(alone.summary.median_minutes_to_1pct, shared.summary.median_minutes_to_1pct);
    EXPECT_EQ(alone.summary.fraction_within_1pct_10min, shared.summary.fraction_within_1pct_10min);
    EXPECT_EQ(alone.summary.vanilla_step, shared.summary.vanilla_step);
  }
}

TEST(MpiWorkSharing, ACalibrationRunIsTheSingleProcessOne) {
  // Whole verdicts at 16 seeds, each on one rank's thread: GPOMDP at α = β = 0.1, δ = 30 %, and
  // the same scaled by 1 + δ (biased by exactly δ), whose verdicts differ from the first's. At
  // least 10 of 16 must pass (fail): 7 misses at a rate of 0.1 have P = 5.0e-4.
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  const verify::Problem problem = testing::DoubleIntegrator();
  for (const double scale : {1.0, 1.3}) {
    const auto verdict = [&](std::uint64_t seed) {
      verify::VerdictOptions o;
      o.relative_tolerance = 0.3;
      o.false_failure_rate = 0.1;
      o.false_pass_rate = 0.1;
      o.seed = seed;
      return verify::VerifyUnbiased(
                 [scale](const verify::EpisodeBatch& b) -> Eigen::VectorXd {
                   return scale * EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
                 },
                 problem, o)
          .verdict;
    };
    const verify::RepeatedVerdicts alone = verify::RepeatVerdict(verdict, 70, 16);
    const verify::RepeatedVerdicts shared = verify::RepeatVerdict(verdict, 70, 16, &sharing);
    EXPECT_EQ(shared.verdicts, alone.verdicts) << "scale " << scale;
    EXPECT_GE(alone.Count(scale == 1.0 ? verify::Verdict::kPass : verify::Verdict::kFail), 10)
        << "scale " << scale;
  }
}

// The message every rank must see for a fault in piece i.
std::string FaultMessage(long long i, const std::string& what) {
  return "policy " + std::to_string(i) + " (rank " + std::to_string(i % Size()) + " of " +
         std::to_string(Size()) + "): " + what;
}

TEST(MpiWorkSharing, AThrowingPieceEndsTheStepOnEveryRankWithTheLowestPiecesError) {
  const MpiWorkSharing sharing(MPI_COMM_WORLD);
  const auto faulty = [](long long i) {
    if (i == 9 || i == 4) throw std::invalid_argument("refused " + std::to_string(i));
    if (i == 7) throw std::runtime_error("broke");
    return Piece(i);
  };
  try {
    (void)sharing.All(0, 12, "policy", faulty, WorkSharing::Threads::kThreads);
    ADD_FAILURE() << "no exception on rank " << Rank();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), FaultMessage(4, "refused 4"));
  }
  // A runtime error stays one; the sharing is usable after a fault.
  try {
    (void)sharing.All(
        0, 12, "policy", [&](long long i) { return i >= 5 ? faulty(i + 2) : Piece(i); },
        WorkSharing::Threads::kInOrder);
    ADD_FAILURE() << "no exception on rank " << Rank();
  } catch (const std::invalid_argument&) {
    ADD_FAILURE() << "a runtime error became an invalid argument";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), FaultMessage(5, "broke"));
  }
  EXPECT_EQ(sharing.All(0, 3, "policy", Piece, WorkSharing::Threads::kThreads),
            (std::vector<std::string>{Piece(0), Piece(1), Piece(2)}));
  EXPECT_THROW((void)sharing.All(0, -1, "policy", Piece, WorkSharing::Threads::kThreads),
               std::invalid_argument);
  EXPECT_THROW((void)sharing.All(-1, 3, "policy", Piece, WorkSharing::Threads::kThreads),
               std::invalid_argument);
}

}  // namespace mpi_work_sharing_test
}  // namespace natgrad::mpi
