// Time to a verdict at a fixed budget on the cart-pole (N = 300, the paper's centre policy): the
// C++ side of the Python path's comparison. bench/python_verdict_benchmark.py runs the same
// checks (same problem, options, seed and estimators) from Python; docs/benchmarks.md has both.
#include <benchmark/benchmark.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/verify/verify_unbiased.h"

namespace natgrad::verify {
namespace {

const Problem& CartPoleProblem() {
  static const Problem problem = Problem::FiniteHorizonLq(CartPole(), CartPoleCentrePolicy(), 300);
  return problem;
}

// δ = 10 %, the defaults otherwise, and a budget of 20 000 episodes, which the plan exceeds: the
// run is the pilot and the budget's batches at sizes 2 and 20, the same work on both sides.
VerdictOptions BudgetOptions() {
  VerdictOptions options;
  options.relative_tolerance = 0.1;
  options.max_episodes = 20'000;
  options.seed = 1;
  return options;
}

// REINFORCE without a baseline: the mean over episodes of (Σ_t ∇log π_t)(Σ_t γ^t c_t).
void BM_VerdictCartPoleReinforce(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(VerifyUnbiased(
        [](const EpisodeBatch& b) { return EstimateReinforce(b.scored, Baseline::kNone).gradient; },
        CartPoleProblem(), BudgetOptions()));
  }
}
BENCHMARK(BM_VerdictCartPoleReinforce)->Unit(benchmark::kMillisecond);

// The score of episode 0's first step: an estimator that costs nothing, so the run is the
// sampling and the harness alone (the Python path's per-batch overhead is the difference).
void BM_VerdictCartPoleFirstScore(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(VerifyUnbiased(
        [](const EpisodeBatch& b) -> Eigen::VectorXd { return b.scored[0].scores.col(0); },
        CartPoleProblem(), BudgetOptions()));
  }
}
BENCHMARK(BM_VerdictCartPoleFirstScore)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace natgrad::verify
