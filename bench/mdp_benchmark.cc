// Exact finite-MDP references on gridworlds (docs/benchmarks.md): V, Q, J, ∇J and F by
// UMFPACK, for 10⁴ and 9·10⁴ states (the 10⁶-state figure is a timed run, recorded there).
#include <benchmark/benchmark.h>

#include "natgrad/model/gridworld.h"
#include "natgrad/reference/finite_mdp_reference.h"

namespace natgrad {
namespace {

void BM_GridworldReference(benchmark::State& state) {
  const Eigen::Index side = state.range(0);
  const FiniteMdp mdp = Gridworld(side, side, 0.1, 0.99);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(12);
  theta(0) = theta(3) = 1.0;  // prefer north and east, towards the goal
  const GibbsPolicy policy(side * side, 4, GridworldFeatures(side, side), theta);
  for (auto _ : state) {
    const reference::FiniteMdpReference ref(mdp, policy);
    benchmark::DoNotOptimize(ref.Gradient().data());
  }
  state.SetItemsProcessed(state.iterations() * side * side);
}
BENCHMARK(BM_GridworldReference)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace natgrad
