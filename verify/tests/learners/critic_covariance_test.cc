#include "natgrad/learners/critic_covariance.h"

#include <iostream>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/learners/nac_diagnostics.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/math/sample_intervals.h"
#include "natgrad/model/cart_pole.h"

namespace natgrad {
namespace critic_covariance_test {

// The critic's squared error in the Fisher metric, (ŵ − w*)ᵀF(ŵ − w*), after n transitions of
// one stream at the frozen policy.
double FisherSquaredError(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                          const CriticCovariance& c, long long n, RandomSeed seed) {
  LstdqCritic critic(QuadraticFeatureCount(system.state_dim()), policy.ParameterCount(),
                     {.gamma = system.gamma()});
  TransitionStream stream(system, CartPoleAcceptableRegion{}, seed);
  for (long long t = 0; t < n; ++t) UpdateCritic(critic, policy, stream.Next(policy));
  const Eigen::VectorXd error = critic.w() - c.exact_w;
  return error.dot(c.fisher * error);
}

TEST(CriticCovariance, VanishesWithoutTransitionNoise) {
  // Deterministic transitions: the exact critic's TD error is 0 up to round-off (costs of
  // order 1–100, so ~1e-12), and with it the covariance and the predicted angle.
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.0);
  const CriticCovariance c = EstimateCriticCovariance(
      system, CartPoleCentrePolicy(), CartPoleAcceptableRegion{}, 20000, RandomSeed{61, 0});
  EXPECT_LT(c.td_error_sd, 1e-9);
  EXPECT_LT(PredictedMedianAngle(c, 100, 200, RandomSeed{62, 0}), 1e-6);
}

TEST(CriticCovariance, PredictsTheCriticsMeanSquaredError) {
  // The sandwich's prediction E[(ŵ − w*)ᵀF(ŵ − w*)] ≈ tr(FΣ_w)/n against the mean over 40
  // independent streams of the critic's actual squared error, at the paper's noise (γ = 0.99,
  // centre policy, n = 36 000, the whole 10-minute budget). The squared errors' coefficient
  // of variation measured 0.67–0.69, so the mean of 40 has one of 0.11: the band [0.6, 1.5]
  // for the ratio is 3.7σ below and 4.7σ above (the upper tail of the skewed sum is the heavier),
  // a false-failure rate of ~1e-3 by the normal approximation. Measured ratio: 1.07 here,
  // 0.87 and 0.91 over 40 and 60 other streams.
  // Negative control: a prediction with a standard deviation off by a factor of 2 (Σ_w/(4n))
  // must fall outside the band.
  const LinearQuadraticSystem system = CartPole(0.99);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const CriticCovariance c = EstimateCriticCovariance(system, policy, CartPoleAcceptableRegion{},
                                                      1'000'000, RandomSeed{63, 0});
  constexpr long long kTransitions = 36'000;
  constexpr int kStreams = 40;
  double mean = 0.0;
  for (int s = 0; s < kStreams; ++s) {
    mean += FisherSquaredError(system, policy, c, kTransitions,
                               RandomSeed{64, static_cast<std::uint64_t>(s)}) /
            kStreams;
  }
  const double predicted = (c.fisher * c.w_covariance).trace() / kTransitions;
  std::cout << "mean squared error over " << kStreams
            << " streams / predicted: " << mean / predicted << "\n";
  EXPECT_GE(mean / predicted, 0.6);
  EXPECT_LE(mean / predicted, 1.5);
  const double off_by_two = mean / (predicted / 4.0);
  EXPECT_FALSE(off_by_two >= 0.6 && off_by_two <= 1.5) << "the band cannot see a factor of 2";
  // The TD noise the docs quote: ≈ 5.7 at the centre policy.
  EXPECT_NEAR(c.td_error_sd, 5.7, 0.3);
}

TEST(CriticResampler, IsExactWithoutTransitionNoise) {
  // Deterministic transitions: every piece's Σφ̂δ is 0 up to round-off, so every replicate is
  // w* (relative 1e-6: Â of the replicate has κ up to ~1e8 in the equilibrated scale).
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.0);
  const CriticResampler resampler(
      system, CartPoleCentrePolicy(), CartPoleAcceptableRegion{},
      {.starts = 5, .start_length = 1000, .block_length = 500, .stream_length = 20000},
      RandomSeed{67, 0});
  RandomEngine engine = RandomSeed{68, 0}.Engine();
  const Eigen::VectorXd& exact = resampler.covariance().exact_w;
  EXPECT_LT((resampler.DrawW(3000, engine) - exact).norm(), 1e-6 * exact.norm());
  EXPECT_LT(ResampledMedianAngle(resampler, 3000, 50, RandomSeed{69, 0}), 1e-6);
}

TEST(CriticResampler, PredictsTheMedianAngleOfIndependentStreams) {
  // At 0.01 × the paper's noise (γ = 0.99, centre policy) the resampled median angle after
  // 36 000 transitions against the median over 60 independent streams of LSTD-Q(0) as NAC
  // runs it. The measured median's distribution-free 99.9 % interval misses an exact
  // prediction with probability ≤ 1e-3 (the false-failure rate). Measured: 34° predicted, 39°
  // measured, interval [27°, 47°]. Negative control: the prediction for a tenth of the
  // transitions (52°) must fall outside, so the interval can see a tenfold error in
  // the information.
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.01);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const CriticResampler resampler(system, policy, CartPoleAcceptableRegion{}, {},
                                  RandomSeed{70, 0});
  constexpr long long kTransitions = 36000;
  std::vector<double> measured;
  for (int s = 0; s < 60; ++s) {
    measured.push_back(FrozenCriticAngles(system, policy, CartPoleAcceptableRegion{}, 0.0,
                                          {kTransitions},
                                          RandomSeed{71, static_cast<std::uint64_t>(s)})[0]
                           .value_or(3.14159));
  }
  const Interval interval = MedianInterval(measured, 0.999);
  const double predicted = ResampledMedianAngle(resampler, kTransitions, 1000, RandomSeed{72, 0});
  const double control =
      ResampledMedianAngle(resampler, kTransitions / 10, 1000, RandomSeed{72, 0});
  std::cout << "measured median " << Degrees(Quantile(measured, 0.5)) << "° in ["
            << Degrees(interval.low) << "°, " << Degrees(interval.high) << "°], predicted "
            << Degrees(predicted) << "°, control " << Degrees(control) << "°\n";
  EXPECT_GE(predicted, interval.low);
  EXPECT_LE(predicted, interval.high);
  EXPECT_FALSE(control >= interval.low && control <= interval.high)
      << "the interval cannot see a tenfold error in the transitions";
}

TEST(CriticCovariance, RefusesEmptyStreamsAndDraws) {
  const LinearQuadraticSystem system = CartPole(0.99);
  EXPECT_THROW(
      EstimateCriticCovariance(system, CartPoleCentrePolicy(), nullptr, 0, RandomSeed{65, 0}),
      std::invalid_argument);
  const CriticCovariance c =
      EstimateCriticCovariance(system, CartPoleCentrePolicy(), nullptr, 2000, RandomSeed{65, 0});
  EXPECT_THROW(PredictedMedianAngle(c, 0, 10, RandomSeed{66, 0}), std::invalid_argument);
  EXPECT_THROW(PredictedMedianAngle(c, 10, 0, RandomSeed{66, 0}), std::invalid_argument);
  const CriticResampler resampler(
      system, CartPoleCentrePolicy(), nullptr,
      {.starts = 2, .start_length = 100, .block_length = 100, .stream_length = 2000},
      RandomSeed{65, 1});
  RandomEngine engine = RandomSeed{66, 1}.Engine();
  EXPECT_THROW(resampler.DrawW(99, engine), std::invalid_argument);
  EXPECT_THROW(ResampledMedianAngle(resampler, 200, 0, RandomSeed{66, 2}), std::invalid_argument);
  EXPECT_THROW(CriticResampler(system, CartPoleCentrePolicy(), nullptr,
                               {.block_length = 2000, .stream_length = 1000}, RandomSeed{65, 2}),
               std::invalid_argument);
}

}  // namespace critic_covariance_test
}  // namespace natgrad
