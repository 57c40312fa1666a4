// The Fisher verdict on the double integrator (N = 5, γ = 0.9, δ = 10 %): per-episode
// estimates of F_N = Σ_t E[F(θ, x_t)] pass, the gain block built from the outer product of
// the state sums fails, and the summed point Fisher — whose F_ηη is the same constant in every
// batch, an entry T² cannot test — is checked through that relation: shifted, it fails by
// name. Each pass has a false-failure rate of 1e-4 (plus the chance of an inconclusive
// verdict, docs/verification.md).
#include <string>

#include <gtest/gtest.h>

#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/fisher_estimates.h"

namespace natgrad::verify {
namespace fisher_verdict_test {

using testing::OuterProductOfStateSums;
using testing::SummedPointFisher;
using testing::SummedScoreOuterProducts;

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.seed = SeedFromEnvironment(17);
  return o;
}

// The mean over the batch's episodes of a per-episode matrix.
template <class PerEpisode>
MatrixEstimator Averaged(PerEpisode per_episode) {
  return [per_episode](const EpisodeBatch& batch) {
    Eigen::MatrixXd mean = per_episode(batch.episodes.front(), *batch.policy);
    for (std::size_t e = 1; e < batch.episodes.size(); ++e) {
      mean += per_episode(batch.episodes[e], *batch.policy);
    }
    return Eigen::MatrixXd(mean / static_cast<double>(batch.episodes.size()));
  };
}

TEST(FisherVerdict, UnbiasedEstimatesPassWithEntriesNamedByParameterPairs) {
  const Problem problem = testing::DoubleIntegrator();
  const VerdictReport sampled =
      VerifyFisher(Averaged(&SummedScoreOuterProducts), problem, Options());
  EXPECT_EQ(sampled.verdict, Verdict::kPass) << sampled.Describe();
  EXPECT_EQ(sampled.labels, (std::vector<std::string>{"(K[0][0], K[0][0])", "(K[0][0], K[0][1])",
                                                      "(K[0][0], eta[0])", "(K[0][1], K[0][1])",
                                                      "(K[0][1], eta[0])", "(eta[0], eta[0])"}));
  const VerdictReport analytic = VerifyFisher(Averaged(&SummedPointFisher), problem, Options());
  EXPECT_EQ(analytic.verdict, Verdict::kPass) << analytic.Describe();
}

TEST(FisherVerdict, TheOuterProductOfStateSumsFails) {
  const VerdictReport r =
      VerifyFisher(Averaged(&OuterProductOfStateSums), testing::DoubleIntegrator(), Options());
  EXPECT_EQ(r.verdict, Verdict::kFail) << r.Describe();
}

TEST(FisherVerdict, AConstantEntryOffItsTargetIsNamedAndFails) {
  // F_ηη of the summed point Fisher is 2(N + 1) in every batch: 1 % more breaks the relation
  // that T² cannot see. An estimator with F's mean would have to deviate rarely and hugely
  // there: the verdict fails, naming the entry.
  const VerdictReport r =
      VerifyFisher(Averaged([](const Episode& e, const GaussianLinearPolicy& policy) {
                     Eigen::MatrixXd F = SummedPointFisher(e, policy);
                     F(2, 2) *= 1.01;
                     return F;
                   }),
                   testing::DoubleIntegrator(), Options());
  EXPECT_EQ(r.verdict, Verdict::kFail) << r.Describe();
  ASSERT_FALSE(r.sizes.empty());
  EXPECT_EQ(r.sizes.front().broken_relation, "(eta[0], eta[0])") << r.Describe();
  EXPECT_NE(r.reason.find("was fixed by the others in all"), std::string::npos) << r.reason;
}

}  // namespace fisher_verdict_test
}  // namespace natgrad::verify
