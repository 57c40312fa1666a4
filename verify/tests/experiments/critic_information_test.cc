#include "app/experiments/critic_information.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad::app {
namespace critic_information_test {

CriticInformationOptions NoiseFree() {
  CriticInformationOptions o;
  o.angle_noise_scales = {0.0};
  o.checkpoints = {1000, 2000};
  o.streams = 6;  // the fewest with a bounded 95 % median interval
  o.optimum_noise_scales = {0.0};
  o.optimum_transitions = 1000;
  o.optimum_runs = 3;
  o.draws = 20;
  o.resampling = {.starts = 2, .start_length = 1000, .block_length = 500, .stream_length = 10000};
  return o;
}

TEST(CriticInformation, WithoutNoiseTheCriticIsExactAndTheStepStaysAtTheOptimum) {
  // Deterministic transitions: LSTD-Q is exact once A is invertible, so the measured and both
  // predicted angles vanish (round-off: 1e-6 rad), and the policy-iteration step from K*
  // keeps J within 1 % for every run and every draw, as it would with the exact w.
  const CriticInformation info = RunCriticInformation(NoiseFree());
  ASSERT_EQ(info.angles.size(), 1u);
  for (const CriticAnglePoint& p : info.angles[0].points) {
    EXPECT_LT(p.measured, 1e-6);
    EXPECT_LT(p.interval.high, 1e-6);
    EXPECT_LT(p.gaussian, 1e-6);
    EXPECT_LT(p.resampled, 1e-6);
  }
  EXPECT_LT(info.angles[0].td_error_sd, 1e-9);
  ASSERT_EQ(info.optimum.size(), 1u);
  const OptimumStepLevel& step = info.optimum[0];
  EXPECT_EQ(step.within, step.runs);
  EXPECT_EQ(step.gaussian_share, 1.0);
  EXPECT_EQ(step.resampled_share, 1.0);
  EXPECT_GT(step.excess_at_start, 0.0);  // σ(η = 5) is above σ_min
  EXPECT_LT(step.excess_at_start, 1e-4);
}

TEST(CriticInformation, RefusesOptionsNamingTheField) {
  const auto refusal = [](auto change) {
    CriticInformationOptions o = NoiseFree();
    change(o);
    try {
      o.Validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(refusal([](auto& o) { o.checkpoints = {500}; }),
            "checkpoints: must be >= 1000, got 500");
  EXPECT_EQ(refusal([](auto& o) {
              o.checkpoints = {2000, 2000};
            }),
            "checkpoints: must be >= 2001, got 2000");
  EXPECT_EQ(refusal([](auto& o) { o.angle_noise_scales = {-1.0}; }).substr(0, 19),
            "angle_noise_scales:");
  EXPECT_EQ(refusal([](auto& o) { o.confidence = 1.0; }).substr(0, 11), "confidence:");
  EXPECT_EQ(refusal([](auto& o) { o.resampling.starts = 0; }),
            "resampling.starts: must be >= 1, got 0");
}

}  // namespace critic_information_test
}  // namespace natgrad::app
