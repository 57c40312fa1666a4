// Verdicts whose batches are shared over MPI ranks (VerdictOptions::work_sharing, an
// MpiWorkSharing), run under mpirun with 1, 2 and 3 ranks (label `mpi`): the verdicts are the
// bits of a single process's, so a check's report is the same for any rank count; an estimate
// refused on one rank fails the check on every rank, naming the batch and the rank that
// computed it. (How the pieces are dealt, gathered and faulted: mpi_work_sharing_test.cc.)
#include <mpi.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/mpi/mpi_work_sharing.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/mpi_world.h"

namespace natgrad::verify {
namespace mpi_verdicts_test {

using testing::Rank;
using testing::Size;

bool SameBits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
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

TEST(MpiVerdicts, AVerdictIsTheSingleProcessVerdictBitForBit) {
  const Problem problem = testing::DoubleIntegrator();
  const mpi::MpiWorkSharing sharing(MPI_COMM_WORLD);
  VerdictOptions options;
  options.relative_tolerance = 0.2;
  options.seed = 11;
  options.max_episodes = 300'000;
  const BatchEstimator gpomdp = [](const EpisodeBatch& b) {
    return EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
  };
  const VerdictReport alone = VerifyUnbiased(gpomdp, problem, options);
  options.work_sharing = &sharing;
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
  options.work_sharing = nullptr;
  ExpectSameReport(VerifyConsistent(enac, problem, limit, options), consistent);
  const Eigen::VectorXd wrong = 1.2 * limit;
  const VerdictReport failing = VerifyConsistent(enac, problem, wrong, options);
  EXPECT_EQ(failing.verdict, Verdict::kFail) << failing.Describe();
  options.work_sharing = &sharing;
  ExpectSameReport(failing, VerifyConsistent(enac, problem, wrong, options));
}

TEST(MpiVerdicts, AnEstimateRefusedOnOneRankFailsTheCheckOnEveryRank) {
  // The last rank's estimator returns NaN: the verdict's own input check refuses it there, and
  // every rank throws its message with the batch and the rank.
  const mpi::MpiWorkSharing sharing(MPI_COMM_WORLD);
  VerdictOptions options;
  options.work_sharing = &sharing;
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

}  // namespace mpi_verdicts_test
}  // namespace natgrad::verify
