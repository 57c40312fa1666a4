// Episodic learning of movement primitives on the reaching task (section 4.2): one primitive
// per DOF, each optimised independently from w = 0, while every trial executes all DOFs once
// (each DOF with its own exploration draws). After every `episodes_per_update` trials each DOF
// steps w ← w − Δw:
//
//   kEnac:      Table 2 with γ = 1 and the constant basis function (EpisodicNacCritic), then
//               forgetting β (step 5.2); Δw = (κ/σ²)·ŵ. Since ŵ estimates F⁻¹∇J = σ²(ΦᵀΦ)⁻¹∇J,
//               the step κ(ΦᵀΦ)⁻¹∇J does not depend on the exploration σ.
//   kReinforce: episodic REINFORCE with the leave-one-out optimal baseline; Δw = α·ĝ/(g − y_0)².
//               Φ and so ∇J's dependence on w scale with g − y_0: the division makes one α
//               serve DOFs of every amplitude, as κ does for eNAC.
//
// The trace records the noise-free cost Σ_k C_k(w_k) after every update; a run whose cost
// exceeds 10⁶ times its initial cost has diverged and ends there with cost +∞. DOF k of run r draws
// from RandomStream(seed, r·K + k): one seed gives the same runs whatever the thread count.
#ifndef NATGRAD_DMP_REACHING_LEARNER_H_
#define NATGRAD_DMP_REACHING_LEARNER_H_

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "natgrad/dmp/reaching_task.h"

namespace natgrad {

enum class ReachingMethod { kEnac, kReinforce };

struct ReachingLearningOptions {
  int trials = 400;
  int episodes_per_update = 15;
  double step = 120.0;  // κ for eNAC, α for REINFORCE (docs/dmp.md: best of grids, 120 and 30)
  double beta = 0.0;    // eNAC's forgetting factor
};

struct ReachingTracePoint {
  int trials;   // 0 for the initial weights
  double cost;  // Σ_k C_k(w_k), noise-free
};

struct ReachingRun {
  std::vector<ReachingTracePoint> trace;
  std::vector<Eigen::VectorXd> weights;  // per DOF, after the last update
};

// @throws std::invalid_argument if `dofs` is empty, trials < 1, episodes_per_update < 1
//   (< 2 for kReinforce's baseline), the step is not finite and > 0, or β ∉ [0, 1].
ReachingRun LearnReaching(const std::vector<ReachingTask>& dofs, ReachingMethod method,
                          const ReachingLearningOptions& options, std::uint64_t seed, int run);

// The first trial count at which the trace's cost is ≤ level, or −1 if it never is.
int TrialsToReach(const ReachingRun& run, double level);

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
                                         ReachingMethod method,
                                         const ReachingLearningOptions& options, std::uint64_t seed,
                                         int runs);

}  // namespace natgrad

#endif  // NATGRAD_DMP_REACHING_LEARNER_H_
