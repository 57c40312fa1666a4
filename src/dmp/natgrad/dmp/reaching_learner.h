// Episodic learning of movement primitives on the reaching task (section 4.2): one primitive
// per DOF, each optimised independently from w = 0, while every trial executes all DOFs once
// (each DOF with its own exploration draws). After every `episodes_per_update` trials each DOF
// takes the direction of EpisodicDirection (γ = 1) and steps w ← w − Δw:
//
//   kEnac:      Table 2 with the constant basis function, then forgetting β (step 5.2);
//               Δw = (κ/σ²)·ŵ. Since ŵ estimates F⁻¹∇J = σ²(ΦᵀΦ)⁻¹∇J, the step κ(ΦᵀΦ)⁻¹∇J
//               does not depend on the exploration σ.
//   kReinforce, kGpomdp: episodic REINFORCE or GPOMDP with the leave-one-out optimal baseline;
//               Δw = α·ĝ/(g − y_0)². Φ and so ∇J's dependence on w scale with g − y_0: the
//               division makes one α serve DOFs of every amplitude, as κ does for eNAC.
//
// The trace records the noise-free cost Σ_k C_k(w_k) after every update; a run whose cost
// exceeds 10⁶ times its initial cost has diverged and ends there (ReachingTermination::
// kDiverged, its last point that cost). DOF k draws from
// first.Offset(k): a caller running R runs gives run r the streams from r·K, and one seed gives
// the same runs whatever the thread count.
#ifndef NATGRAD_DMP_REACHING_LEARNER_H_
#define NATGRAD_DMP_REACHING_LEARNER_H_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/estimators/episodic_direction.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {

struct ReachingLearningOptions {
  int trials = 400;
  int episodes_per_update = 15;
  double step = 120.0;  // κ for eNAC, α for REINFORCE (docs/dmp.md: best of grids, 120 and 30)
  double beta = 0.0;    // eNAC's forgetting factor

  // @throws std::invalid_argument naming the field: trials ≥ 1, episodes_per_update ≥ 1
  //   (≥ 2 for the leave-one-out baselines of kReinforce and kGpomdp), step finite and > 0,
  //   β ∈ [0, 1].
  void Validate(EpisodicMethod method) const;
};

struct ReachingTracePoint {
  int trials;   // 0 for the initial weights
  double cost;  // Σ_k C_k(w_k), noise-free
};

enum class ReachingTermination {
  kCompleted,  // all trials the options allow were run
  kDiverged,   // the cost passed 10⁶ times the initial one: the run stopped there
};

struct ReachingRun {
  std::vector<ReachingTracePoint> trace;
  std::vector<Eigen::VectorXd> weights;  // per DOF, after the last update
  ReachingTermination termination = ReachingTermination::kCompleted;
  std::string message;  // trials run, final cost, and for kDiverged the step to reduce

  [[nodiscard]] bool completed() const { return termination == ReachingTermination::kCompleted; }
};

// @throws std::invalid_argument if `dofs` is empty, or as ReachingLearningOptions::Validate.
ReachingRun LearnReaching(const std::vector<ReachingTask>& dofs, EpisodicMethod method,
                          const ReachingLearningOptions& options, RandomSeed first);

}  // namespace natgrad

#endif  // NATGRAD_DMP_REACHING_LEARNER_H_
