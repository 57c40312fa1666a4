// Time to a verdict at a fixed budget on the cart-pole (N = 300, the paper's centre policy), and
// on a one-step scalar problem where sampling costs next to nothing: the C++ side of the Python
// path's comparison. bench/python_verdict_benchmark.py runs the same checks (problem, options,
// seed, estimators) from Python, interleaved with these; docs/benchmarks.md has both.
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

// x' = x/2 + u + w, Q = R = 1, Σ_0 = Σ_T = 0.1, μ_0 = 1/2, K = 0, η = 0, one step (N = 0).
const Problem& ScalarProblem() {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  static const Problem problem = Problem::FiniteHorizonLq(
      LinearQuadraticSystem(0.5 * one, one, one, one, 0.1 * one, 0.1 * one,
                            Eigen::VectorXd::Constant(1, 0.5), 1.0),
      GaussianLinearPolicy(Eigen::MatrixXd::Zero(1, 1), Eigen::VectorXd::Zero(1), 0.1), 0);
  return problem;
}

// δ = 10 %, the defaults otherwise, and a budget the plan exceeds (20 000 episodes on the
// cart-pole, 200 000 on the scalar problem): the run is the pilot and the budget's batches at
// sizes 2 and 20, the same work on both sides.
VerdictOptions BudgetOptions(long long episodes) {
  VerdictOptions options;
  options.relative_tolerance = 0.1;
  options.max_episodes = episodes;
  options.seed = 1;
  return options;
}

// REINFORCE without a baseline: the mean over episodes of (Σ_t ∇log π_t)(Σ_t γ^t c_t).
void BM_VerdictCartPoleReinforce(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(VerifyUnbiased(
        [](const EpisodeBatch& b) { return EstimateReinforce(b.scored, Baseline::kNone).gradient; },
        CartPoleProblem(), BudgetOptions(20'000)));
  }
}
BENCHMARK(BM_VerdictCartPoleReinforce)->Unit(benchmark::kMillisecond);

// The score of episode 0's first step: an estimator that costs nothing, so the run is the
// sampling and the harness alone; on the scalar problem, where both cost little, the Python
// path's per-batch overhead is the difference.
Eigen::VectorXd FirstScore(const EpisodeBatch& b) { return b.scored[0].scores.col(0); }

void BM_VerdictCartPoleFirstScore(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(VerifyUnbiased(FirstScore, CartPoleProblem(), BudgetOptions(20'000)));
  }
}
BENCHMARK(BM_VerdictCartPoleFirstScore)->Unit(benchmark::kMillisecond);

void BM_VerdictScalarFirstScore(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(VerifyUnbiased(FirstScore, ScalarProblem(), BudgetOptions(200'000)));
  }
}
BENCHMARK(BM_VerdictScalarFirstScore)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace natgrad::verify
