#include "app/experiments/reaching_experiment.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "app/experiments/parallel_for.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/reference/open_loop_lq_reference.h"

namespace natgrad::app {

std::optional<int> TrialsToReach(const ReachingRun& run, double level) {
  for (const ReachingTracePoint& p : run.trace) {
    if (p.cost <= level) return p.trials;
  }
  return std::nullopt;
}

namespace {

std::optional<int> MedianTrials(const std::vector<ReachingRun>& runs, double level) {
  std::vector<double> trials;  // a run that never gets there: +∞
  for (const ReachingRun& run : runs) {
    const std::optional<int> t = TrialsToReach(run, level);
    trials.push_back(t ? *t : std::numeric_limits<double>::infinity());
  }
  const double median = Quantile(trials, 0.5, QuantileRule::kLower);
  if (!std::isfinite(median)) return std::nullopt;
  return static_cast<int>(median);
}

}  // namespace

ReachingExperiment RunReachingExperiment(const std::vector<ReachingTask>& dofs,
                                         EpisodicMethod method,
                                         const ReachingLearningOptions& options, std::uint64_t seed,
                                         int runs) {
  if (runs < 1) {
    throw std::invalid_argument("a reaching experiment needs >= 1 run, got " +
                                std::to_string(runs));
  }
  ReachingExperiment e{std::vector<ReachingRun>(runs), 0.0, 0.0, std::nullopt, std::nullopt};
  for (const ReachingTask& task : dofs) {
    e.initial_cost += task.Cost(Eigen::VectorXd::Zero(task.primitive().weight_count()));
    e.optimal_cost += task.Cost(reference::OpenLoopLqReference(task.LqProblem()).Minimiser());
  }
  ParallelFor(runs, [&](int r) {
    e.runs[r] = LearnReaching(dofs, method, options,
                              RandomSeed{seed, static_cast<std::uint64_t>(r) * dofs.size()});
  });
  const double gap = e.initial_cost - e.optimal_cost;
  e.median_trials_to_low_cost = MedianTrials(e.runs, e.optimal_cost + 0.1 * gap);
  e.median_trials_to_converged = MedianTrials(e.runs, e.optimal_cost + 0.01 * gap);
  return e;
}

}  // namespace natgrad::app
