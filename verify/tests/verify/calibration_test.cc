// Calibration (ctest label `calibration`, not in the default run): the stated false-failure
// rate is the true one. CheckUnbiased on a correct estimator (REINFORCE without baseline) is
// repeated over 400 seeds; its p-values must be uniform on (0, 1): a binned χ² test with 10
// equal bins at rate 1e-3. Its power is shown by the negative control: the p-values of a
// biased estimator (offset by twice the detectable bias) are not uniform. The verdicts' pass
// and fail rates are checked against α and β below.
#include <array>
#include <functional>
#include <iostream>
#include <string>

#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/double_integrator.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace calibration_test {

constexpr int kRepetitions = 400;
constexpr int kBins = 10;

EpisodicLqProblem CalibrationProblem() {
  RandomEngine engine = RandomStream(130, 0);
  RandomLqProblem lq = DrawRandomLqProblem({.state_dim = 2, .action_dim = 1, .gamma = 0.9}, engine);
  return {std::move(lq.system), std::move(lq.policy), 8};
}

UnbiasedCheckOptions Options(std::uint64_t seed) {
  return {.batches = 60, .episodes_per_batch = 10, .false_failure_rate = 0.05, .seed = seed};
}

Eigen::VectorXd Reinforce(const std::vector<Episode>& e, const GaussianLinearPolicy& p,
                          double gamma) {
  return EstimateReinforce(e, p, gamma, Baseline::kNone).gradient;
}

double UniformityPValue(const EpisodicGradientEstimator& estimator) {
  const EpisodicLqProblem problem = CalibrationProblem();
  std::array<int, kBins> counts{};
  for (int r = 0; r < kRepetitions; ++r) {
    const MeanTestResult result =
        CheckUnbiased(estimator, problem, Options(1000 + static_cast<std::uint64_t>(r)));
    ++counts[std::min(kBins - 1, static_cast<int>(result.p_value * kBins))];
  }
  const double expected = static_cast<double>(kRepetitions) / kBins;
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  const double uniformity = boost::math::cdf(
      boost::math::complement(boost::math::chi_squared_distribution<double>(kBins - 1), chi2));
  std::cout << "p-value histogram:";
  for (int c : counts) std::cout << ' ' << c;
  std::cout << "  (chi2 " << chi2 << ", p " << uniformity << ")\n";
  return uniformity;
}

TEST(Calibration, PValuesOfACorrectEstimatorAreUniform) {
  EXPECT_GT(UniformityPValue(&Reinforce), 1e-3);
}

TEST(Calibration, NegativeControlPValuesOfABiasedEstimatorAreNot) {
  // The bias: twice the test's detectable bias (its ≈ 50 %-power bias, from a pilot run).
  const Eigen::VectorXd bias =
      2.0 * CheckUnbiased(&Reinforce, CalibrationProblem(), Options(1)).detectable_bias;
  EXPECT_LT(UniformityPValue([&](const auto& e, const auto& p, double g) {
              return Eigen::VectorXd(Reinforce(e, p, g) + bias);
            }),
            1e-3);
}

// The verdicts' error rates, in both designs (sequential and fixed size), with and without the
// control variates (the consistency verdict has none: its two runs are alike): 300 verdicts at
// α = β = 0.1 and δ = 30 % (to keep each verdict near 0.1 s) on the double integrator and on a
// 10-state MDP. A correct
// estimator must fail at most as often as Binomial(300, α) allows at rate 1e-3 (≤ 47 fails) and be
// inconclusive at most 5 % of the time (the plan aims at a decisive verdict in ≥ 99.9 %); one
// biased by exactly δ — its estimate scaled by 1 + δ, a bias of δ·‖∇J_N‖ — must pass at most as
// often as Binomial(300, β) allows (≤ 47 passes).
constexpr int kVerdicts = 300;
constexpr int kMaxBinomialCount = 47;  // P(Binomial(300, 0.1) > 47) = 8.0e-4

struct Design {
  Stopping stopping;
  bool control_variates;
  bool mdp;  // the 10-state MDP of problem_test (N = 10) instead of the double integrator
};

class CalibratedVerdicts : public ::testing::TestWithParam<Design> {};

Problem DesignProblem() {
  if (!CalibratedVerdicts::GetParam().mdp) return testing::DoubleIntegrator();
  const RandomMdp r = testing::TenStateMdp();
  return Problem::EpisodicMdp(r.mdp, r.policy, 10);
}

// The hand-written REINFORCE on the double integrator, natgrad's (optimal baseline) on the MDP.
BatchEstimator DesignEstimator() {
  if (!CalibratedVerdicts::GetParam().mdp) return testing::HandReinforce{};
  return [](const EpisodeBatch& b) {
    return EstimateReinforce(b.scored, Baseline::kOptimal).gradient;
  };
}

VerdictOptions CalibrationOptions(std::uint64_t seed, Design design) {
  VerdictOptions o;
  o.stopping = design.stopping;
  o.control_variates = design.control_variates;
  o.relative_tolerance = 0.3;
  o.false_failure_rate = 0.1;
  o.false_pass_rate = 0.1;
  o.seed = seed;
  return o;
}

// Counts of pass, fail and inconclusive over kVerdicts seeds of `verdict` (RepeatVerdict, the
// calibration run of natgrad check --repetitions).
std::array<int, 3> VerdictCounts(const std::function<VerdictReport(const VerdictOptions&)>& verdict,
                                 std::vector<int> batch_sizes = {2, 20}) {
  const Design design = CalibratedVerdicts::GetParam();
  const RepeatedVerdicts repeated = RepeatVerdict(
      [&](std::uint64_t seed) {
        VerdictOptions o = CalibrationOptions(seed, design);
        o.batch_sizes = batch_sizes;
        return verdict(o).verdict;
      },
      5000, kVerdicts);
  const std::array<int, 3> counts = {repeated.Count(Verdict::kPass), repeated.Count(Verdict::kFail),
                                     repeated.Count(Verdict::kInconclusive)};
  std::cout << "verdicts: " << counts[0] << " pass, " << counts[1] << " fail, " << counts[2]
            << " inconclusive\n";
  return counts;
}

// δ = 30 %: the estimate scaled by 1.3 is biased by exactly δ·‖target‖.
Eigen::VectorXd ScaledByOnePlusDelta(const Eigen::VectorXd& estimate) { return 1.3 * estimate; }

TEST_P(CalibratedVerdicts, ACorrectEstimatorFailsAtMostAlphaAndOtherwiseUsuallyPasses) {
  const Problem problem = DesignProblem();
  const BatchEstimator estimator = DesignEstimator();
  const std::array<int, 3> counts =
      VerdictCounts([&](const VerdictOptions& o) { return VerifyUnbiased(estimator, problem, o); });
  EXPECT_LE(counts[1], kMaxBinomialCount);
  EXPECT_LE(counts[2], 0.05 * kVerdicts);
}

TEST_P(CalibratedVerdicts, AnEstimatorBiasedByExactlyDeltaPassesAtMostBeta) {
  const Problem problem = DesignProblem();
  const BatchEstimator estimator = DesignEstimator();
  const std::array<int, 3> counts = VerdictCounts([&](const VerdictOptions& o) {
    return VerifyUnbiased([&](const EpisodeBatch& b) { return ScaledByOnePlusDelta(estimator(b)); },
                          problem, o);
  });
  EXPECT_LE(counts[0], kMaxBinomialCount);
}

// The consistency verdict at the same rates: eNAC at n = 20 against its exact limit, and the
// same eNAC scaled by 1 + δ (its limit then off by exactly δ).
Eigen::VectorXd Enac(const EpisodeBatch& batch) {
  return EstimateEpisodicNac(batch.scored, batch.gamma, EnacBaseline::kConstant).w;
}

TEST_P(CalibratedVerdicts, AConsistentEstimatorFailsAtMostAlphaAndOtherwiseUsuallyPasses) {
  const Problem problem = DesignProblem();
  const std::array<int, 3> counts = VerdictCounts(
      [&](const VerdictOptions& o) {
        return VerifyConsistent(&Enac, problem, problem.targets().episodic_nac_limit, o);
      },
      {20});
  EXPECT_LE(counts[1], kMaxBinomialCount);
  EXPECT_LE(counts[2], 0.05 * kVerdicts);
}

TEST_P(CalibratedVerdicts, AnEstimatorConvergingDeltaAwayPassesAtMostBeta) {
  const Problem problem = DesignProblem();
  const std::array<int, 3> counts = VerdictCounts(
      [&](const VerdictOptions& o) {
        return VerifyConsistent([](const EpisodeBatch& b) { return ScaledByOnePlusDelta(Enac(b)); },
                                problem, problem.targets().episodic_nac_limit, o);
      },
      {20});
  EXPECT_LE(counts[0], kMaxBinomialCount);
}

INSTANTIATE_TEST_SUITE_P(EveryDesign, CalibratedVerdicts,
                         ::testing::Values(Design{Stopping::kSequential, false, false},
                                           Design{Stopping::kFixedSize, false, false},
                                           Design{Stopping::kSequential, true, false},
                                           Design{Stopping::kFixedSize, true, false},
                                           Design{Stopping::kSequential, false, true},
                                           Design{Stopping::kFixedSize, false, true},
                                           Design{Stopping::kSequential, true, true},
                                           Design{Stopping::kFixedSize, true, true}),
                         [](const ::testing::TestParamInfo<Design>& info) {
                           return std::string(info.param.stopping == Stopping::kSequential
                                                  ? "Sequential"
                                                  : "FixedSize") +
                                  (info.param.control_variates ? "WithControlVariates" : "") +
                                  (info.param.mdp ? "OnAFiniteMdp" : "");
                         });

}  // namespace calibration_test
}  // namespace natgrad::verify
