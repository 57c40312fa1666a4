#include "natgrad/learners/nac_diagnostics.h"

#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "natgrad/learners/nac_learner.h"
#include "natgrad/learners/true_gradient_learner.h"
#include "natgrad/model/cart_pole.h"

namespace natgrad {
namespace nac_diagnostics_test {

TEST(FrozenCriticAngles, VanishOnceTheCriticIsExact) {
  // Deterministic transitions: LSTD-Q is exact once A is invertible (lstdq_critic_test); before
  // the first 16 transitions A is singular and there is no angle.
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.0);
  const std::vector<std::optional<double>> angles = FrozenCriticAngles(
      system, CartPoleCentrePolicy(), CartPoleAcceptableRegion{}, 0.0, {1, 2000}, RandomSeed{3, 0});
  EXPECT_FALSE(angles[0].has_value());
  ASSERT_TRUE(angles[1].has_value());
  EXPECT_LT(*angles[1], 1e-6);
}

TEST(FrozenCriticAngles, SeeThePapersTransitionNoise) {
  // Provenance: seed 3, centre policy, γ = 0.99, Σ_T = 0.001 I: after 1 000 transitions the
  // critic is tens of degrees off (docs/learners.md measures the 100 initial policies).
  const std::vector<std::optional<double>> angles =
      FrozenCriticAngles(CartPole(0.99), CartPoleCentrePolicy(), CartPoleAcceptableRegion{}, 0.0,
                         {1000}, RandomSeed{3, 0});
  ASSERT_TRUE(angles[0].has_value());
  EXPECT_GT(*angles[0], 10.0 * std::numbers::pi / 180.0);
}

TEST(FrozenCriticAngles, RefusesCheckpointsThatAreNotIncreasing) {
  EXPECT_THROW(FrozenCriticAngles(CartPole(0.99), CartPoleCentrePolicy(),
                                  CartPoleAcceptableRegion{}, 0.0, {5, 5}, RandomSeed{3, 0}),
               std::invalid_argument);
  EXPECT_THROW(FrozenCriticAngles(CartPole(0.99), CartPoleCentrePolicy(),
                                  CartPoleAcceptableRegion{}, 0.0, {0}, RandomSeed{3, 0}),
               std::invalid_argument);
}

TEST(CompareWithNaturalSteps, TheTrueNaturalGradientHasAngleZeroAndItsOppositeNearPi) {
  const LinearQuadraticSystem system = CartPole(0.99);
  const Trace natural = RunTrueGradient(system, CartPoleCentrePolicy(), TrueGradient::kNatural,
                                        NacOptions().step, {30, 60, 90}, kCartPoleTimeStep)
                            .trace;
  const std::vector<NaturalStepComparison> steps =
      CompareWithNaturalSteps(system, natural, kPaperSigmaMin);
  ASSERT_EQ(steps.size(), 3u);
  for (const NaturalStepComparison& step : steps) {
    EXPECT_LT(step.angle, 1e-6);
    // The trust region caps the whole step, [ΔK; Δη], at Fisher length 0.5 (NacOptions).
    EXPECT_LE(step.fisher_length, 0.5 + 1e-9);
    EXPECT_GT(step.fisher_length, 0.0);
  }
  // The reversed trace steps uphill: each step is the previous natural step undone, whose
  // direction at the later point is close to +F⁻¹∇J, so the angle is near π.
  const Trace reversed(natural.rbegin(), natural.rend());
  for (const NaturalStepComparison& step :
       CompareWithNaturalSteps(system, reversed, kPaperSigmaMin)) {
    EXPECT_GT(step.angle, 0.9 * std::numbers::pi);
  }
}

}  // namespace nac_diagnostics_test
}  // namespace natgrad
