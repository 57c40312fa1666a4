// The paper's experiment 4.2 on movement primitives: independent runs of one learning method
// (dmp/reaching_learner.h) on a set of DOFs, measured against the closed-form optimum.
#ifndef NATGRAD_APP_EXPERIMENTS_REACHING_EXPERIMENT_H_
#define NATGRAD_APP_EXPERIMENTS_REACHING_EXPERIMENT_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "natgrad/dmp/reaching_learner.h"

namespace natgrad::app {

// The first trial count at which the run's cost is ≤ level, if it ever is.
std::optional<int> TrialsToReach(const ReachingRun& run, double level);

// Independent runs 0 … R − 1 of one method (OpenMP over runs; the result does not depend on
// the thread count), measured against the closed-form optimum: "low cost" is 90 % of the
// possible improvement, C ≤ C* + 0.1·(C(0) − C*), "converged" 99 %, C ≤ C* + 0.01·(C(0) − C*),
// with C* = Σ_k C_k(w_k*) from OpenLoopLqReference::Minimiser.
struct ReachingExperiment {
  std::vector<ReachingRun> runs;
  double initial_cost;  // Σ_k C_k(0)
  double optimal_cost;  // C*
  // Medians over the runs, a run that never gets there counting as +∞ (so empty when more
  // than half never get there).
  std::optional<int> median_trials_to_low_cost, median_trials_to_converged;
};

// @throws std::invalid_argument as LearnReaching, or if runs < 1.
ReachingExperiment RunReachingExperiment(const std::vector<ReachingTask>& dofs,
                                         EpisodicMethod method,
                                         const ReachingLearningOptions& options, std::uint64_t seed,
                                         int runs);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_REACHING_EXPERIMENT_H_
