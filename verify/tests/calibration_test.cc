// Calibration (ctest label `calibration`, not in the default run): the stated false-failure
// rate is the true one. CheckUnbiased on a correct estimator (REINFORCE without baseline) is
// repeated over 400 seeds; its p-values must be uniform on (0, 1): a binned χ² test with 10
// equal bins at rate 1e-3. Its power is shown by the negative control: the p-values of a
// biased estimator (offset by twice the detectable bias) are not uniform.
#include <array>
#include <iostream>

#include <boost/math/distributions/chi_squared.hpp>
#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/random_lq_problem.h"

namespace natgrad::verify {
namespace {

constexpr int kRepetitions = 400;
constexpr int kBins = 10;

EpisodicLqProblem Problem() {
  RandomEngine engine = RandomStream(130, 0);
  RandomLqProblem lq =
      DrawRandomLqProblem({.state_dim = 2, .action_dim = 1, .gamma = 0.9}, engine);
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
  const EpisodicLqProblem problem = Problem();
  std::array<int, kBins> counts{};
  for (int r = 0; r < kRepetitions; ++r) {
    const MeanTestResult result =
        CheckUnbiased(estimator, problem, Options(1000 + static_cast<std::uint64_t>(r)));
    ++counts[std::min(kBins - 1, static_cast<int>(result.p_value * kBins))];
  }
  const double expected = static_cast<double>(kRepetitions) / kBins;
  double chi2 = 0.0;
  for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
  const double uniformity = boost::math::cdf(boost::math::complement(
      boost::math::chi_squared_distribution<double>(kBins - 1), chi2));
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
  const Eigen::VectorXd bias = 2.0 * CheckUnbiased(&Reinforce, Problem(), Options(1)).detectable_bias;
  EXPECT_LT(UniformityPValue([&](const auto& e, const auto& p, double g) {
              return Eigen::VectorXd(Reinforce(e, p, g) + bias);
            }),
            1e-3);
}

}  // namespace
}  // namespace natgrad::verify
