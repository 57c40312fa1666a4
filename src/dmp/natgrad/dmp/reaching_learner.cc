#include "natgrad/dmp/reaching_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"

namespace natgrad {
namespace {

// A cost 10⁶ times the initial one means the steps diverge; stopping there keeps the weights
// far from overflowing the forcing term.
constexpr double kDivergence = 1e6;

// Σ_k C_k(w_k); +∞ once a step overflowed a weight (the primitive cannot be rolled out).
double TotalCost(const std::vector<ReachingTask>& dofs, const std::vector<Eigen::VectorXd>& w) {
  double total = 0.0;
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (!w[k].allFinite()) return std::numeric_limits<double>::infinity();
    total += dofs[k].Cost(w[k]);
  }
  return total;
}

}  // namespace

void ReachingLearningOptions::Validate(EpisodicMethod method) const {
  RequireOptionAtLeast("trials", trials, 1);
  RequireOptionAtLeast("episodes_per_update", episodes_per_update,
                       method == EpisodicMethod::kEnac ? 1 : 2);
  RequireOptionPositive("step", step);
  RequireOptionIn("beta", beta, 0.0, 1.0);
}

ReachingRun LearnReaching(const std::vector<ReachingTask>& dofs, EpisodicMethod method,
                          const ReachingLearningOptions& o, RandomSeed first) {
  if (dofs.empty()) throw std::invalid_argument("reaching needs at least one DOF");
  o.Validate(method);
  const std::size_t K = dofs.size();
  std::vector<RandomEngine> engines;
  std::vector<EpisodicDirection> directions;
  ReachingRun result;
  for (std::size_t k = 0; k < K; ++k) {
    engines.push_back(first.Offset(k).Engine());
    directions.emplace_back(method, dofs[k].primitive().weight_count(), EnacBaseline::kConstant,
                            o.beta);
    result.weights.push_back(Eigen::VectorXd::Zero(dofs[k].primitive().weight_count()));
  }
  result.trace.push_back({0, TotalCost(dofs, result.weights)});
  for (int trials = 0; trials + o.episodes_per_update <= o.trials;) {
    trials += o.episodes_per_update;
    for (std::size_t k = 0; k < K; ++k) {
      std::vector<EpisodeScores> batch;
      for (int e = 0; e < o.episodes_per_update; ++e) {
        batch.push_back(dofs[k].Sample(result.weights[k], engines[k]).scored);
      }
      // κ/σ² for eNAC's natural gradient, α/(g − y_0)² for the vanilla ones.
      const double scale =
          method == EpisodicMethod::kEnac ? dofs[k].sigma() : dofs[k].goal() - dofs[k].start();
      result.weights[k] -= o.step / (scale * scale) * directions[k].Next(batch, 1.0);
    }
    const double cost = TotalCost(dofs, result.weights);
    result.trace.push_back({trials, cost});
    // !(≤) also stops a cost that is NaN.
    if (!(cost <= kDivergence * result.trace.front().cost)) {
      result.termination = ReachingTermination::kDiverged;
      break;
    }
  }
  const ReachingTracePoint& last = result.trace.back();
  result.message = std::to_string(last.trials) + " trials; final cost " + FormatNumber(last.cost);
  if (!result.completed()) {
    result.message += ": diverged, past " + FormatNumber(kDivergence) +
                      " times the initial cost; reduce the step " + FormatNumber(o.step);
  }
  return result;
}

}  // namespace natgrad
