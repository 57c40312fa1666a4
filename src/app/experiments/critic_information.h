// NAC's information limit on the cart-pole (γ = 0.99), predicted and measured
// (learners/critic_covariance.h):
//
//   angles:   at the centre policy, frozen, for each transition-noise level: the median over
//             independent streams of the Fisher-metric angle between LSTD-Q(0)'s w and w* after
//             each checkpoint (with its distribution-free interval), next to the Gaussian
//             (sandwich) and the resampled predictions from other streams;
//   optimum:  at the optimal gain K* (η = 5, σ = σ_min + 0.0067: J within 2e-5 of J*), one
//             ideal policy-iteration step (learners/policy_improvement.h) with a critic
//             estimated from `transitions` transitions at the frozen policy: the share of
//             runs that land within 1 % of J* (with its Clopper–Pearson interval), next to the
//             share predicted by the Gaussian and the resampled critic. Without noise the
//             critic is exact and every run stays; a share near 0 says that no actor could
//             use a critic of that budget, however it steps.
//
// Level j's measured streams draw from RandomSeed(seed, j).Substream(i), its resampler from
// RandomSeed(seed, 100 + j) and its predictions from RandomSeed(seed, 200 + j); the optimum
// test uses 300 + j, 400 + j and 500 + j. Parallel over streams (OpenMP): the result does not
// depend on the number of threads.
#ifndef NATGRAD_APP_EXPERIMENTS_CRITIC_INFORMATION_H_
#define NATGRAD_APP_EXPERIMENTS_CRITIC_INFORMATION_H_

#include <cstdint>
#include <vector>

#include "natgrad/learners/critic_covariance.h"
#include "natgrad/math/sample_intervals.h"

namespace natgrad::app {

struct CriticInformationOptions {
  double gamma = 0.99;
  std::vector<double> angle_noise_scales = {1.0, 0.1, 0.01};  // Σ_T = scale · 0.01Σ_0
  std::vector<long long> checkpoints = {1000, 3000, 10000, 36000};
  int streams = 60;
  std::vector<double> optimum_noise_scales = {1.0, 0.01, 1e-6, 0.0};
  long long optimum_transitions = 36000;  // the 10-minute budget at 60 Hz
  int optimum_runs = 40;
  double optimum_eta = 5.0;
  double excess = 0.01;  // "within 1 % of J*"
  int draws = 2000;      // per prediction
  double confidence = 0.95;
  CriticResamplingOptions resampling;
  std::uint64_t seed = 1;

  // @throws std::invalid_argument naming the field: γ ∈ (0, 1), noise scales ≥ 0 and
  //   non-empty, checkpoints increasing and ≥ resampling.start_length, counts ≥ 1,
  //   excess > 0, confidence ∈ (0, 1), or as CriticResamplingOptions::Validate.
  void Validate() const;
};

struct CriticAnglePoint {
  long long transitions;
  double measured;    // median angle over the streams, radians
  Interval interval;  // its distribution-free interval at `confidence`
  double gaussian;    // PredictedMedianAngle
  double resampled;   // ResampledMedianAngle
};

struct CriticAngleLevel {
  double noise_scale;
  double td_error_sd;  // √E[δ²] of the exact critic
  std::vector<CriticAnglePoint> points;
};

struct OptimumStepLevel {
  double noise_scale;
  double excess_at_start;  // J(K*, σ(η))/J* − 1 (J* = J(K*, σ_min) with this level's Σ_T)
  int within, runs;        // measured: runs within (1 + excess)·J* after the step
  Interval interval;       // Clopper–Pearson interval of within/runs
  double gaussian_share;   // predicted from ŵ ~ N(w*, Σ_w/n)
  double resampled_share;  // predicted from CriticResampler
};

struct CriticInformation {
  std::vector<CriticAngleLevel> angles;
  std::vector<OptimumStepLevel> optimum;
};

// @throws std::invalid_argument as CriticInformationOptions::Validate.
CriticInformation RunCriticInformation(const CriticInformationOptions& options);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_CRITIC_INFORMATION_H_
