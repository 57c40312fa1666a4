// Exact finite-MDP references on gridworlds (docs/benchmarks.md): V, Q, J, ∇J and F by one
// UMFPACK factorisation, for 10⁴, 9·10⁴ and 10⁶ states (the last timed once per repetition);
// the same for a policy of the user's own (a one-hidden-layer network of 1 004 parameters)
// against natgrad's Gibbs policy of as many features, and the network's own evaluation; and
// the policy-evaluation solve (I − γP_π)V = c_π sparse (UMFPACK) against dense (LU) on
// mid-size gridworlds.
#include <cmath>
#include <utility>

#include <Eigen/LU>
#include <Eigen/UmfPackSupport>
#include <benchmark/benchmark.h>

#include "natgrad/model/gridworld.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "support/neural_mdp_policy.h"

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

// A network on 20 state features of 40 hidden units and the gridworld's 4 actions:
// 20·40 + 40 + 4·40 + 4 = 1 004 parameters; its features φ(s)_j = sin(1 + 3s + j), its θ_p
// = 0.1·cos(2p + 1). And a Gibbs policy of as many features, (0.01·sin(0.7r + 1.3p)) on row r.
constexpr Eigen::Index kNetworkFeatures = 20, kHidden = 40;

testing::NeuralMdpPolicy Network(Eigen::Index S) {
  Eigen::MatrixXd phi(S, kNetworkFeatures);
  for (Eigen::Index s = 0; s < S; ++s) {
    for (Eigen::Index j = 0; j < kNetworkFeatures; ++j) phi(s, j) = std::sin(1.0 + 3.0 * s + j);
  }
  Eigen::VectorXd theta(testing::NeuralMdpPolicy::Parameters(kNetworkFeatures, kHidden, 4));
  for (Eigen::Index p = 0; p < theta.size(); ++p) theta(p) = 0.1 * std::cos(2.0 * p + 1.0);
  return {std::move(phi), kHidden, 4, std::move(theta)};
}

GibbsPolicy ManyFeatureGibbs(Eigen::Index S, Eigen::Index d) {
  Eigen::MatrixXd features(S * 4, d);
  for (Eigen::Index r = 0; r < S * 4; ++r) {
    for (Eigen::Index p = 0; p < d; ++p) features(r, p) = 0.01 * std::sin(0.7 * r + 1.3 * p);
  }
  return GibbsPolicy(S, 4, std::move(features), Eigen::VectorXd::Zero(d));
}

void BM_NetworkReference(benchmark::State& state) {
  const Eigen::Index side = state.range(0);
  const FiniteMdp mdp = Gridworld(side, side, 0.1, 0.99);
  const testing::NeuralMdpPolicy policy = Network(side * side);
  for (auto _ : state) {
    const reference::FiniteMdpReference ref(mdp, policy);
    benchmark::DoNotOptimize(ref.Gradient().data());
  }
}

void BM_GibbsReferenceOfAsManyFeatures(benchmark::State& state) {
  const Eigen::Index side = state.range(0);
  const FiniteMdp mdp = Gridworld(side, side, 0.1, 0.99);
  const GibbsPolicy policy = ManyFeatureGibbs(side * side, Network(1).ParameterCount());
  for (auto _ : state) {
    const reference::FiniteMdpReference ref(mdp, policy);
    benchmark::DoNotOptimize(ref.Gradient().data());
  }
}

// The network's probabilities and scores at every state, once: its own evaluation.
void BM_NetworkEvaluation(benchmark::State& state) {
  const Eigen::Index S = state.range(0) * state.range(0);
  const testing::NeuralMdpPolicy policy = Network(S);
  for (auto _ : state) {
    double sum = 0.0;
    for (Eigen::Index s = 0; s < S; ++s) sum += policy.Scores(s).sum() + policy.Probabilities(s)(0);
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_NetworkReference)->Arg(32)->Arg(100)->Unit(benchmark::kSecond);
BENCHMARK(BM_NetworkReference)->Arg(316)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_GibbsReferenceOfAsManyFeatures)->Arg(32)->Arg(100)->Unit(benchmark::kSecond);
BENCHMARK(BM_GibbsReferenceOfAsManyFeatures)->Arg(316)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(BM_NetworkEvaluation)->Arg(32)->Arg(100)->Arg(316)->Unit(benchmark::kMillisecond);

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
