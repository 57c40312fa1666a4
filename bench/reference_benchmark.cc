// Cost of the closed-form references (docs/benchmarks.md records the figures): the Schur
// Stein solve by state dimension, and J, ∇J and F for the paper's 30-DOF humanoid example
// (60 states, 30 actions, 1830 policy parameters), infinite and finite horizon.
#include <benchmark/benchmark.h>

#include "natgrad/math/stein_equation.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "natgrad/verify/random_lq_problem.h"

namespace natgrad {
namespace {

verify::RandomLqProblem Humanoid() {
  RandomEngine engine = RandomStream(30, 0);
  return verify::DrawRandomLqProblem(
      {.state_dim = 60, .action_dim = 30, .gamma = 0.99, .discounted_radius = 0.95}, engine);
}

void BM_SteinSolve(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  RandomEngine engine = RandomStream(1, 0);
  Eigen::MatrixXd F = StandardNormalVector(n * n, engine).reshaped(n, n);
  F *= 0.95 / SpectralRadius(F);
  const Eigen::MatrixXd C = verify::RandomSpd(n, engine);
  for (auto _ : state) benchmark::DoNotOptimize(SolveStein(F, C));
  state.SetComplexityN(n);
}
BENCHMARK(BM_SteinSolve)->RangeMultiplier(2)->Range(4, 128)->Complexity(benchmark::oNCubed);

void BM_HumanoidDiscountedJGradFisher(benchmark::State& state) {
  const verify::RandomLqProblem p = Humanoid();
  for (auto _ : state) {
    const reference::DiscountedLqReference ref(p.system, p.policy);
    benchmark::DoNotOptimize(ref.J());
    benchmark::DoNotOptimize(ref.Gradient().data());
    benchmark::DoNotOptimize(ref.Fisher().data());
  }
}
BENCHMARK(BM_HumanoidDiscountedJGradFisher)->Unit(benchmark::kMillisecond);

// The same policy in the general form (Parameterised): the chain rule's dense Fisher matrix
// Dᵀ(Σ⁻¹ ⊗ M)D + [½ tr(Σ⁻¹S_pΣ⁻¹S_q)] instead of natgrad's block formulas.
void BM_HumanoidDiscountedParameterised(benchmark::State& state) {
  const verify::RandomLqProblem p = Humanoid();
  const ParameterisedGaussianPolicy general = Parameterised(p.policy);
  for (auto _ : state) {
    const reference::DiscountedLqReference ref(p.system, general);
    benchmark::DoNotOptimize(ref.Gradient().data());
    benchmark::DoNotOptimize(ref.Fisher().data());
  }
}
BENCHMARK(BM_HumanoidDiscountedParameterised)->Unit(benchmark::kMillisecond);

void BM_HumanoidNaturalGradient(benchmark::State& state) {
  const verify::RandomLqProblem p = Humanoid();
  const reference::DiscountedLqReference ref(p.system, p.policy);
  for (auto _ : state) benchmark::DoNotOptimize(ref.NaturalGradient().data());
}
BENCHMARK(BM_HumanoidNaturalGradient)->Unit(benchmark::kMillisecond);

void BM_HumanoidFiniteHorizon100(benchmark::State& state) {
  const verify::RandomLqProblem p = Humanoid();
  for (auto _ : state) {
    const reference::FiniteHorizonLqReference ref(p.system, p.policy, 100);
    benchmark::DoNotOptimize(ref.Gradient().data());
  }
}
BENCHMARK(BM_HumanoidFiniteHorizon100)->Unit(benchmark::kMillisecond);

void BM_HumanoidRiccati(benchmark::State& state) {
  const verify::RandomLqProblem p = Humanoid();
  for (auto _ : state) benchmark::DoNotOptimize(reference::SolveDiscountedRiccati(p.system));
}
BENCHMARK(BM_HumanoidRiccati)->Unit(benchmark::kMillisecond);

void BM_CartPoleReference(benchmark::State& state) {
  const LinearQuadraticSystem system = CartPole();
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  for (auto _ : state) {
    const reference::DiscountedLqReference ref(system, policy);
    benchmark::DoNotOptimize(ref.NaturalGradient().data());
  }
}
BENCHMARK(BM_CartPoleReference)->Unit(benchmark::kMicrosecond);

void BM_CartPoleReferenceParameterised(benchmark::State& state) {
  const LinearQuadraticSystem system = CartPole();
  const ParameterisedGaussianPolicy general = Parameterised(CartPoleCentrePolicy());
  for (auto _ : state) {
    const reference::DiscountedLqReference ref(system, general);
    benchmark::DoNotOptimize(ref.NaturalGradient().data());
  }
}
BENCHMARK(BM_CartPoleReferenceParameterised)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace natgrad
