// Statistical check of the closed-form J against Monte Carlo on the cart-pole, with its
// negative control. Default seed 2026, overridable by NATGRAD_SEED.
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/verify/seed.h"

namespace natgrad {
namespace monte_carlo_cost_test {

// Two-sided z-test at false-failure rate 1e-4 per assertion: |z| ≤ 3.891.
constexpr double kCriticalZ = 3.891;
constexpr int kEpisodes = 4000;
// γ = 0.95: Monte Carlo estimates J_N for N = 700 and is compared with J_N's closed form;
// J − J_N is below 1e-12·J (asserted), so this checks the infinite-horizon J as well.
constexpr int kHorizon = 700;

std::uint64_t Seed() { return verify::SeedFromEnvironment(2026); }

struct Estimate {
  double mean, standard_error;
};

Estimate MonteCarloCost(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy) {
  const EpisodeSampler sampler(system, policy);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kEpisodes; ++i) {
    RandomEngine engine = RandomStream(Seed(), i);
    const double cost = sampler.Sample(kHorizon, engine).DiscountedCost(system.gamma());
    sum += cost;
    sum_sq += cost * cost;
  }
  const double mean = sum / kEpisodes;
  const double variance = (sum_sq - kEpisodes * mean * mean) / (kEpisodes - 1);
  return {mean, std::sqrt(variance / kEpisodes)};
}

TEST(MonteCarloCost, ClosedFormJLiesWithinTheStandardError) {
  const LinearQuadraticSystem system = CartPole();
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Estimate mc = MonteCarloCost(system, policy);
  const double J_N = reference::FiniteHorizonLqReference(system, policy, kHorizon).J();
  const double J = reference::DiscountedLqReference(system, policy).J();
  ASSERT_LT(J - J_N, 1e-12 * J) << "truncation larger than planned";
  const double z = (mc.mean - J_N) / mc.standard_error;
  EXPECT_LE(std::abs(z), kCriticalZ)
      << "seed " << Seed() << ", n = " << kEpisodes << ", MC " << mc.mean << " ± "
      << mc.standard_error << ", closed form " << J_N << ", z = " << z << ", detectable bias "
      << kCriticalZ * mc.standard_error;
}

TEST(MonteCarloCost, NegativeControlRejectsAWrongDiscount) {
  // Inject a known bug: the closed form evaluated at γ = 0.96 instead of 0.95. The test above
  // must have the power to reject it at the same sample size.
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const Estimate mc = MonteCarloCost(CartPole(), policy);
  const double wrong = reference::DiscountedLqReference(CartPole(0.96), policy).J();
  EXPECT_GT(std::abs(mc.mean - wrong) / mc.standard_error, kCriticalZ)
      << "MC " << mc.mean << " ± " << mc.standard_error << " vs wrong closed form " << wrong;
}

}  // namespace monte_carlo_cost_test
}  // namespace natgrad
