// Verdicts in the user's own parameterisation θ ↦ (K, Σ): natgrad's policy through the general
// path draws the same episodes and gives the same verdicts at the same seeds as the specialised
// path; in another parameterisation (a full covariance by its Cholesky factor, a subset of θ)
// GPOMDP on the user's scores passes and a 50 % longer estimate fails. Verdicts at δ = 25 %
// (false-failure rate 1e-4 each, as the other verdict tests).
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/problem.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/matrix_expect.h"

namespace natgrad::verify {
namespace parameterised_problem_test {

using testing::DoubleIntegratorPolicy;
using testing::DoubleIntegratorSystem;

constexpr double kRoundOff = 1e-12;  // one score or target by two routes of the same formula

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.25;
  o.seed = SeedFromEnvironment(13);
  return o;
}

Eigen::VectorXd Gpomdp(const EpisodeBatch& batch) {
  return EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
}

Eigen::VectorXd LongerGpomdp(const EpisodeBatch& batch) { return 1.5 * Gpomdp(batch); }

TEST(ParameterisedProblem, NatgradsPolicyThroughTheGeneralPathDrawsTheSameEpisodes) {
  const Problem special = testing::DoubleIntegrator();
  const Problem general = Problem::FiniteHorizonLq(DoubleIntegratorSystem(),
                                                   Parameterised(DoubleIntegratorPolicy()), 5);
  const EpisodeBatch a = special.Sample({3, 40}, 3), b = general.Sample({3, 40}, 3);
  for (std::size_t e = 0; e < 3; ++e) {
    EXPECT_EQ(a.episodes[e].states, b.episodes[e].states);
    EXPECT_EQ(a.episodes[e].actions, b.episodes[e].actions);
    EXPECT_EQ(a.episodes[e].costs, b.episodes[e].costs);
    EXPECT_MATRICES_NEAR(a.scored[e].scores, b.scored[e].scores,
                         kRoundOff * a.scored[e].scores.norm());
  }
  ASSERT_NE(b.parameterised_policy, nullptr);
  EXPECT_EQ(b.policy, nullptr);
  EXPECT_EQ(general.labels()[0], "theta[0]");
  const ProblemTargets& s = special.targets();
  const ProblemTargets& g = general.targets();
  EXPECT_MATRICES_NEAR(g.gradient, s.gradient, kRoundOff * s.gradient.norm());
  EXPECT_MATRICES_NEAR(g.fisher, s.fisher, kRoundOff * s.fisher.norm());
  EXPECT_MATRICES_NEAR(g.episodic_nac_limit, s.episodic_nac_limit,
                       1e3 * kRoundOff * s.episodic_nac_limit.norm());  // two solves of F w = g
}

TEST(ParameterisedProblem, NatgradsEstimatorsGiveTheSameVerdictsThroughTheGeneralPath) {
  const Problem special = testing::DoubleIntegrator();
  const Problem general = Problem::FiniteHorizonLq(DoubleIntegratorSystem(),
                                                   Parameterised(DoubleIntegratorPolicy()), 5);
  const VerdictOptions o = Options();
  const auto reinforce = [](const EpisodeBatch& batch) {
    return EstimateReinforce(batch.scored, Baseline::kOptimal).gradient;
  };
  const auto enac = [](const EpisodeBatch& batch) {
    return EstimateEpisodicNac(batch.scored, batch.gamma, EnacBaseline::kConstant).w;
  };
  for (const BatchEstimator& estimator : {BatchEstimator(reinforce), BatchEstimator(&Gpomdp)}) {
    const VerdictReport a = VerifyUnbiased(estimator, special, o);
    const VerdictReport b = VerifyUnbiased(estimator, general, o);
    EXPECT_EQ(a.verdict, Verdict::kPass) << a.Describe();
    EXPECT_EQ(b.verdict, a.verdict) << b.Describe();
    EXPECT_EQ(b.episodes, a.episodes);
  }
  VerdictOptions limit = o;
  limit.batch_sizes = {10, 20};
  const VerdictReport a =
      VerifyConsistent(enac, special, special.targets().episodic_nac_limit, limit);
  const VerdictReport b =
      VerifyConsistent(enac, general, general.targets().episodic_nac_limit, limit);
  EXPECT_EQ(b.verdict, a.verdict) << a.Describe() << "\n" << b.Describe();
  EXPECT_EQ(b.episodes, a.episodes);
}

TEST(ParameterisedProblem, VerdictsInAFullCovarianceAndOnASubsetOfTheParameters) {
  // Provenance: a random 3-state, 2-action system (seed 45, γ = 0.9), N = 4; θ = [vec K; L]
  // with L the Cholesky factor of a correlated Σ.
  RandomEngine engine = RandomStream(45, 0);
  const RandomLqProblem p =
      DrawRandomLqProblem({.state_dim = 3, .action_dim = 2, .gamma = 0.9}, engine);
  const GaussianParameterisation map{3, 2, CovarianceParameters::kCholesky, {}, 0.0};
  Eigen::VectorXd theta(map.ParameterCount());
  theta << p.policy.Theta().head(6), 0.7, 0.3, 0.5;
  const ParameterisedGaussianPolicy policy = map.At(theta);
  const std::vector<Problem> problems{
      Problem::FiniteHorizonLq(p.system, policy, 4),
      Problem::FiniteHorizonLq(p.system, policy.Restricted({6, 7, 8, 1}), 4)};
  for (const Problem& problem : problems) {
    const VerdictReport good = VerifyUnbiased(&Gpomdp, problem, Options());
    EXPECT_EQ(good.verdict, Verdict::kPass) << good.Describe();
    const VerdictReport longer = VerifyUnbiased(&LongerGpomdp, problem, Options());
    EXPECT_EQ(longer.verdict, Verdict::kFail) << longer.Describe();
  }
}

}  // namespace parameterised_problem_test
}  // namespace natgrad::verify
