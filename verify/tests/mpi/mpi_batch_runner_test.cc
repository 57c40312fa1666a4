// The MPI batch runner, run under mpirun with 1, 2 and 3 ranks (label `mpi`): its samples and
// the verdicts computed from them are the bits of a single process's (SerialBatchRunner), so
// a check's report is the same for any rank count; an error on one rank reaches every rank as
// the same exception, naming the lowest failing batch and the rank that computed it.
#include "natgrad/verify/mpi/mpi_batch_runner.h"

#include <mpi.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/mpi_world.h"

namespace natgrad::verify {
namespace {

using testing::Rank;
using testing::Size;

// A row that depends on b alone, with bits a reordering or a copy through text would change.
Eigen::VectorXd Row(long long b) {
  Eigen::VectorXd row(3);
  row << std::sin(0.1 * static_cast<double>(b)), std::exp(-1e-3 * static_cast<double>(b)),
      1.0 / (3.0 + static_cast<double>(b));
  return row;
}

bool SameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(MpiBatchRunner, RowsAreTheSerialRowsBitForBit) {
  // Rounds of 4 rows (rounded up to the rank count): fewer rows than ranks, a partial round,
  // several rounds.
  const MpiBatchRunner runner(MPI_COMM_WORLD, 4);
  EXPECT_EQ(runner.size(), Size());
  for (const long long rows : {0LL, 1LL, 2LL, 5LL, 17LL, 1001LL}) {
    const Eigen::MatrixXd distributed = runner.Rows(rows, 3, Row);
    EXPECT_TRUE(SameBits(distributed, SerialBatchRunner().Rows(rows, 3, Row))) << rows << " rows";
  }
}

TEST(MpiBatchRunner, EachRowIsComputedOnceOnOneRank) {
  const MpiBatchRunner runner(MPI_COMM_WORLD, 4);
  long long mine = 0;
  const Eigen::MatrixXd owners = runner.Rows(10, 1, [&](long long b) {
    ++mine;
    return Eigen::VectorXd::Constant(1, static_cast<double>(Rank() + 100 * b));
  });
  long long total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  EXPECT_EQ(total, 10);
  const long long round = (4 + Size() - 1) / Size() * Size();
  for (long long b = 0; b < 10; ++b) {
    EXPECT_EQ(owners(b, 0), static_cast<double>((b % round) % Size() + 100 * b)) << b;
  }
}

void ExpectSameReport(const VerdictReport& a, const VerdictReport& b) {
  EXPECT_EQ(a.Describe(), b.Describe());
  EXPECT_EQ(a.verdict, b.verdict);
  EXPECT_EQ(a.episodes, b.episodes);
  ASSERT_EQ(a.sizes.size(), b.sizes.size());
  for (std::size_t s = 0; s < a.sizes.size(); ++s) {
    EXPECT_TRUE(SameBits(a.sizes[s].mean, b.sizes[s].mean)) << "size " << s;
    EXPECT_EQ(std::memcmp(&a.sizes[s].p_value, &b.sizes[s].p_value, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&a.sizes[s].bias_bound, &b.sizes[s].bias_bound, sizeof(double)), 0);
    EXPECT_EQ(a.sizes[s].batches, b.sizes[s].batches);
  }
}

TEST(MpiBatchRunner, AVerdictIsTheSingleProcessVerdictBitForBit) {
  const Problem problem = testing::DoubleIntegrator();
  const MpiBatchRunner runner(MPI_COMM_WORLD, 1000);
  VerdictOptions options;
  options.relative_tolerance = 0.2;
  options.seed = 11;
  options.max_episodes = 300'000;
  const BatchEstimator gpomdp = [](const EpisodeBatch& b) {
    return EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
  };
  const VerdictReport alone = VerifyUnbiased(gpomdp, problem, options);
  options.batch_runner = &runner;
  const VerdictReport spread = VerifyUnbiased(gpomdp, problem, options);
  EXPECT_EQ(spread.verdict, Verdict::kPass) << spread.Describe();
  ExpectSameReport(alone, spread);

  // The consistency check's Richardson pairs (VerifyLimit) and a failing verdict alike.
  const BatchEstimator enac = [](const EpisodeBatch& b) {
    return EstimateEpisodicNac(b.scored, b.gamma, EnacBaseline::kConstant).w;
  };
  options.batch_sizes = {10, 20};
  options.relative_tolerance = 0.05;
  const Eigen::VectorXd& limit = problem.targets().episodic_nac_limit;
  const VerdictReport consistent = VerifyConsistent(enac, problem, limit, options);
  options.batch_runner = nullptr;
  ExpectSameReport(VerifyConsistent(enac, problem, limit, options), consistent);
  const Eigen::VectorXd wrong = 1.2 * limit;
  const VerdictReport failing = VerifyConsistent(enac, problem, wrong, options);
  EXPECT_EQ(failing.verdict, Verdict::kFail) << failing.Describe();
  options.batch_runner = &runner;
  ExpectSameReport(failing, VerifyConsistent(enac, problem, wrong, options));
}

// The message every rank must see for a fault at `batch` (rounds of 4 rows).
std::string FaultMessage(long long batch, const std::string& what) {
  const long long round = (4 + Size() - 1) / Size() * Size();
  return "batch " + std::to_string(batch) + " (rank " + std::to_string(batch % round % Size()) +
         " of " + std::to_string(Size()) + "): " + what;
}

TEST(MpiBatchRunner, AThrowingBatchEndsTheSampleOnEveryRankWithTheLowestBatchsError) {
  const MpiBatchRunner runner(MPI_COMM_WORLD, 4);
  const auto faulty = [](long long b) -> Eigen::VectorXd {
    if (b == 9 || b == 6) throw std::invalid_argument("refused " + std::to_string(b));
    if (b == 13) throw std::runtime_error("broke");
    return Row(b);
  };
  try {
    (void)runner.Rows(20, 3, faulty);
    ADD_FAILURE() << "no exception on rank " << Rank();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), FaultMessage(6, "refused 6"));
  }
  // A runtime error stays one; the runner is usable after a fault.
  try {
    (void)runner.Rows(20, 3, [&](long long b) { return b >= 8 ? faulty(b + 5) : Row(b); });
    ADD_FAILURE() << "no exception on rank " << Rank();
  } catch (const std::invalid_argument&) {
    ADD_FAILURE() << "a runtime error became an invalid argument";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), FaultMessage(8, "broke"));
  }
  EXPECT_TRUE(SameBits(runner.Rows(7, 3, Row), SerialBatchRunner().Rows(7, 3, Row)));
}

TEST(MpiBatchRunner, AnEstimateRefusedOnOneRankFailsTheCheckOnEveryRank) {
  // The last rank's estimator returns NaN: the verdict's own input check refuses it there, and
  // every rank throws its message with the batch and the rank.
  const MpiBatchRunner runner(MPI_COMM_WORLD, 64);
  VerdictOptions options;
  options.batch_runner = &runner;
  const int last = Size() - 1;
  try {
    (void)VerifyUnbiased(
        [last](const EpisodeBatch& b) -> Eigen::VectorXd {
          Eigen::VectorXd g = EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
          if (Rank() == last) g(1) = std::nan("");
          return g;
        },
        testing::DoubleIntegrator(), options);
    ADD_FAILURE() << "no exception on rank " << Rank();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string where = "batch " + std::to_string(last) + " (rank " + std::to_string(last) +
                              " of " + std::to_string(Size()) + "): batch " + std::to_string(last) +
                              " of 2 episodes";
    EXPECT_EQ(what.rfind(where, 0), 0u) << what;
  }
}

TEST(MpiBatchRunner, RefusesABadRoundSize) {
  EXPECT_THROW(MpiBatchRunner(MPI_COMM_WORLD, 0), std::invalid_argument);
}

}  // namespace
}  // namespace natgrad::verify
