// Speed of sampling and of the LSTD-Q critic (docs/benchmarks.md records the figures):
// cart-pole transitions and episodes per second, and the critic's O(d²) Sherman–Morrison
// update against the naive O(d³) solve, by critic dimension d.
#include <benchmark/benchmark.h>

#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/transition_stream.h"

namespace natgrad {
namespace {

void BM_CartPoleTransitions(benchmark::State& state) {
  TransitionStream stream(CartPole(), CartPoleAcceptableRegion{}, RandomSeed{1, 0});
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  for (auto _ : state) benchmark::DoNotOptimize(stream.Next(policy).cost);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CartPoleTransitions);

void BM_CartPoleEpisodes300(benchmark::State& state) {
  const EpisodeSampler sampler(CartPole(), CartPoleCentrePolicy());
  RandomEngine engine = RandomStream(2, 0);
  for (auto _ : state) benchmark::DoNotOptimize(sampler.Sample(299, engine).costs.back());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CartPoleEpisodes300)->Unit(benchmark::kMicrosecond);

// One LSTD-Q update with d = value_features + parameters, on random features.
void CriticUpdate(benchmark::State& state, bool rank_one) {
  const Eigen::Index d = state.range(0);
  const Eigen::Index p = d / 2, v = d - p;
  LstdqCritic critic(v, p, {.gamma = 0.95, .lambda = 0.5, .rank_one = rank_one});
  RandomEngine engine = RandomStream(3, 0);
  for (Eigen::Index i = 0; i < 2 * d; ++i) {  // make A invertible before timing
    critic.Update(StandardNormalVector(v, engine), StandardNormalVector(p, engine), 1.0,
                  StandardNormalVector(v, engine));
  }
  const Eigen::VectorXd phi = StandardNormalVector(v, engine);
  const Eigen::VectorXd score = StandardNormalVector(p, engine);
  const Eigen::VectorXd next = StandardNormalVector(v, engine);
  for (auto _ : state) {
    critic.Update(phi, score, 1.0, next);
    benchmark::DoNotOptimize(critic.w().data());
  }
  state.SetComplexityN(d);
}
void BM_CriticRankOne(benchmark::State& state) { CriticUpdate(state, true); }
void BM_CriticNaive(benchmark::State& state) { CriticUpdate(state, false); }
BENCHMARK(BM_CriticRankOne)->Arg(16)->Arg(64)->Arg(256)->Complexity(benchmark::oNSquared);
BENCHMARK(BM_CriticNaive)->Arg(16)->Arg(64)->Arg(256)->Complexity(benchmark::oNCubed);

}  // namespace
}  // namespace natgrad
