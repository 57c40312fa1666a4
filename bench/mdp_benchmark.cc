// Exact finite-MDP references on gridworlds (docs/benchmarks.md): V, Q, J, ∇J and F by one
// UMFPACK factorisation, for 10⁴, 9·10⁴ and 10⁶ states (the last timed once per repetition);
// and the policy-evaluation solve (I − γP_π)V = c_π sparse (UMFPACK) against dense (LU) on
// mid-size gridworlds.
#include <Eigen/LU>
#include <Eigen/UmfPackSupport>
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
BENCHMARK(BM_GridworldReference)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

// I − γP_π and c_π of the gridworld's policy above.
struct Evaluation {
  Eigen::SparseMatrix<double> M;
  Eigen::VectorXd c;
};

Evaluation PolicyEvaluation(Eigen::Index side) {
  const FiniteMdp mdp = Gridworld(side, side, 0.1, 0.99);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(12);
  theta(0) = theta(3) = 1.0;
  const GibbsPolicy policy(side * side, 4, GridworldFeatures(side, side), theta);
  const Eigen::Index S = side * side;
  FiniteMdp::Transitions P(S, S);
  Eigen::VectorXd c = Eigen::VectorXd::Zero(S);
  for (Eigen::Index a = 0; a < 4; ++a) {
    Eigen::VectorXd pa(S);
    for (Eigen::Index s = 0; s < S; ++s) pa(s) = policy.Probabilities(s)(a);
    P += pa.asDiagonal() * mdp.P(a);
    c += pa.cwiseProduct(mdp.costs().col(a));
  }
  Eigen::SparseMatrix<double> I(S, S);
  I.setIdentity();
  return {I - 0.99 * Eigen::SparseMatrix<double>(P), c};
}

void BM_SparseEvaluation(benchmark::State& state) {
  const Evaluation e = PolicyEvaluation(state.range(0));
  for (auto _ : state) {
    Eigen::UmfPackLU<Eigen::SparseMatrix<double>> lu(e.M);
    benchmark::DoNotOptimize(Eigen::VectorXd(lu.solve(e.c)).data());
  }
}
BENCHMARK(BM_SparseEvaluation)->Arg(30)->Arg(50)->Unit(benchmark::kMillisecond);

void BM_DenseEvaluation(benchmark::State& state) {
  const Evaluation e = PolicyEvaluation(state.range(0));
  const Eigen::MatrixXd dense(e.M);
  for (auto _ : state) {
    benchmark::DoNotOptimize(Eigen::VectorXd(dense.partialPivLu().solve(e.c)).data());
  }
}
BENCHMARK(BM_DenseEvaluation)->Arg(30)->Arg(50)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace natgrad
