#include "natgrad/dmp/reaching_learner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/reference/open_loop_lq_reference.h"

namespace natgrad {
namespace {

// A cost 10⁶ times the initial one means the steps diverge; stopping there keeps the weights
// far from overflowing the forcing term.
constexpr double kDivergence = 1e6;

void RequireOptions(const std::vector<ReachingTask>& dofs, ReachingMethod method,
                    const ReachingLearningOptions& o) {
  if (dofs.empty()) throw std::invalid_argument("reaching needs at least one DOF");
  const int min_batch = method == ReachingMethod::kReinforce ? 2 : 1;
  if (o.trials < 1 || o.episodes_per_update < min_batch) {
    throw std::invalid_argument("reaching needs >= 1 trial and >= " + std::to_string(min_batch) +
                                " episodes per update, got " + std::to_string(o.trials) + " and " +
                                std::to_string(o.episodes_per_update));
  }
  RequirePositive("reaching step size", o.step);
  RequireInClosedInterval("forgetting factor beta", o.beta, 0.0, 1.0);
}

double TotalCost(const std::vector<ReachingTask>& dofs, const std::vector<Eigen::VectorXd>& w) {
  double total = 0.0;
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (!w[k].allFinite()) return std::numeric_limits<double>::infinity();
    total += dofs[k].Cost(w[k]);
  }
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

}  // namespace

ReachingRun LearnReaching(const std::vector<ReachingTask>& dofs, ReachingMethod method,
                          const ReachingLearningOptions& o, std::uint64_t seed, int run) {
  RequireOptions(dofs, method, o);
  const std::size_t K = dofs.size();
  std::vector<RandomEngine> engines;
  std::vector<EpisodicNacCritic> critics;
  ReachingRun result;
  for (std::size_t k = 0; k < K; ++k) {
    engines.push_back(RandomStream(seed, static_cast<std::uint64_t>(run) * K + k));
    critics.emplace_back(dofs[k].primitive().weight_count(), Baseline::kOptimal);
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
      if (method == ReachingMethod::kEnac) {
        for (const EpisodeScores& s : batch) critics[k].Add(s, 1.0);
        const double sigma = dofs[k].sigma();
        result.weights[k] -= o.step / (sigma * sigma) * critics[k].Solve().w;
        critics[k].Forget(o.beta);
      } else {
        const double amplitude = dofs[k].goal() - dofs[k].start();
        result.weights[k] -= o.step / (amplitude * amplitude) *
                             EstimateReinforce(batch, Baseline::kOptimal).gradient;
      }
    }
    double cost = TotalCost(dofs, result.weights);
    if (cost > kDivergence * result.trace.front().cost) {
      cost = std::numeric_limits<double>::infinity();
    }
    result.trace.push_back({trials, cost});
    if (!std::isfinite(cost)) break;
  }
  return result;
}

int TrialsToReach(const ReachingRun& run, double level) {
  for (const ReachingTracePoint& p : run.trace) {
    if (p.cost <= level) return p.trials;
  }
  return -1;
}

namespace {

std::optional<int> MedianTrials(const std::vector<ReachingRun>& runs, double level) {
  std::vector<double> trials;  // a run that never gets there: +∞
  for (const ReachingRun& run : runs) {
    const int t = TrialsToReach(run, level);
    trials.push_back(t < 0 ? std::numeric_limits<double>::infinity() : t);
  }
  const double median = Quantile(trials, 0.5, QuantileRule::kLower);
  if (!std::isfinite(median)) return std::nullopt;
  return static_cast<int>(median);
}

}  // namespace

ReachingExperiment RunReachingExperiment(const std::vector<ReachingTask>& dofs,
                                         ReachingMethod method,
                                         const ReachingLearningOptions& options, std::uint64_t seed,
                                         int runs) {
  RequireOptions(dofs, method, options);
  if (runs < 1) {
    throw std::invalid_argument("a reaching experiment needs >= 1 run, got " +
                                std::to_string(runs));
  }
  ReachingExperiment e{std::vector<ReachingRun>(runs), 0.0, 0.0, std::nullopt, std::nullopt};
  for (const ReachingTask& task : dofs) {
    e.initial_cost += task.Cost(Eigen::VectorXd::Zero(task.primitive().weight_count()));
    e.optimal_cost += task.Cost(reference::OpenLoopLqReference(task.LqProblem()).Minimiser());
  }
#pragma omp parallel for schedule(dynamic)
  for (int r = 0; r < runs; ++r) e.runs[r] = LearnReaching(dofs, method, options, seed, r);
  const double gap = e.initial_cost - e.optimal_cost;
  e.median_trials_to_low_cost = MedianTrials(e.runs, e.optimal_cost + 0.1 * gap);
  e.median_trials_to_converged = MedianTrials(e.runs, e.optimal_cost + 0.01 * gap);
  return e;
}

}  // namespace natgrad
