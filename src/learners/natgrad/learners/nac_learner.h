// The Natural Actor-Critic with LSTD-Q(λ) (Table 1) on a continuing stream of transitions:
// the critic (LstdqCritic, basis φ = QuadraticFeatures) takes every transition; when the
// natural gradient has converged over a window, ∠(w_{t+1}, w_{t−τ}) ≤ ε for all τ ∈ [0, h],
// the actor steps θ ← θ − Δθ(w) (StepRule, with the all-action Fisher estimate of the states
// seen since the last update) and the critic forgets with β.
#ifndef NATGRAD_LEARNERS_NAC_LEARNER_H_
#define NATGRAD_LEARNERS_NAC_LEARNER_H_

#include <numbers>

#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/learners/step_rule.h"
#include "natgrad/learners/trace.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/rollout/transition_stream.h"

namespace natgrad {

struct NacOptions {
  double lambda = 0.0;                        // eligibility rate λ of LSTD-Q(λ)
  double beta = 0.0;                          // forgetting factor β after an actor step
  double epsilon = std::numbers::pi / 180.0;  // angle threshold ε (the paper's 1°)
  int window = 10;                            // h
  int min_transitions = 30;                   // per update, so that A is determined (d = 16)
  // θ ← θ − 50·w, at most Fisher length 0.5 (docs/learners.md): α = 50 is the largest of
  // {50, 250, 500} with which the true natural gradient converges at σ_min instead of
  // entering a limit cycle; the 0.5 trust region cut the cart-pole runs NAC destabilises
  // with the paper's noise from 33 to 1 of 100 and keeps 100 % within 1 % noise-free.
  StepRule step{StepRule::Kind::kFixed, 50.0, 1.0, 0.5};
  long long max_transitions = 36'000;  // 10 simulated minutes of the cart-pole
  double seconds_per_transition = 1.0 / 60.0;

  // @throws std::invalid_argument naming the field: λ, β ∈ [0, 1], ε finite and > 0, h ≥ 0,
  //   min_transitions ≥ 1, max_transitions ≥ 0, the step rule's, seconds_per_transition > 0.
  void Validate() const;
};

// Table 1's critic evaluation (steps 4.1–4.3) for one transition of an LQ stream: the
// quadratic basis φ(x) of x_t and x_{t+1}, the score of u_t, and the trace cleared when the
// stream reset after this transition.
void UpdateCritic(LstdqCritic& critic, const GaussianLinearPolicy& policy, const Transition& t);

// @throws std::invalid_argument as NacOptions::Validate, or for a policy that does not fit the
//   system.
LearnerSummary RunNac(const LinearQuadraticSystem& system, const GaussianLinearPolicy& initial,
                      TransitionStream::Region inside, const NacOptions& options, RandomSeed seed);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_NAC_LEARNER_H_
