// The episodic actor on an LQ system: each update samples `episodes_per_update` episodes of
// N + 1 steps from p(x_0) with the current policy, takes the direction of EpisodicDirection
// (eNAC's w with forgetting β, or REINFORCE's or GPOMDP's ∇J_N with optimal baselines) and
// steps θ ← θ − Δθ (StepRule), whose Fisher metric is the all-action F̂ of the update's
// episodes.
#ifndef NATGRAD_LEARNERS_EPISODIC_LEARNER_H_
#define NATGRAD_LEARNERS_EPISODIC_LEARNER_H_

#include "natgrad/estimators/episodic_direction.h"
#include "natgrad/learners/step_rule.h"
#include "natgrad/learners/trace.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {

struct EpisodicOptions {
  int horizon = 59;  // N: costs c_0 … c_N (1 s of cart-pole)
  int episodes_per_update = 5;
  int updates = 100;
  double beta = 0.0;  // eNAC's forgetting factor
  // eNAC's baseline: the constant of Table 2, or kStartState, φ(x_0)ᵀv for random start
  // states, which needs more episodes per update (or forgetting) than unknowns (docs/learners.md).
  EnacBaseline enac_baseline = EnacBaseline::kConstant;
  StepRule step;
  double seconds_per_step = 1.0 / 60.0;

  // @throws std::invalid_argument naming the field: horizon ≥ 0, episodes_per_update ≥ 2
  //   (REINFORCE's and GPOMDP's leave-one-out baselines), updates ≥ 0, β ∈ [0, 1], the step
  //   rule's, seconds_per_step > 0.
  void Validate() const;
};

// Episode e (counted over all updates) draws from seed.Substream(e).
// @throws std::invalid_argument as EpisodicOptions::Validate, or for a policy that does not
//   fit the system.
LearnerSummary RunEpisodic(const LinearQuadraticSystem& system, const GaussianLinearPolicy& initial,
                           EpisodicMethod method, const EpisodicOptions& options, RandomSeed seed);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_EPISODIC_LEARNER_H_
