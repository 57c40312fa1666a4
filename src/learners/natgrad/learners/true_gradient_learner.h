// The paper's analytic baselines: gradient descent on the closed-form J with the true vanilla
// gradient ∇J or the true natural gradient F⁻¹∇J (DiscountedLqReference), one update at each
// of the given sample counts (in the paper, the times at which NAC updates). A step that would
// leave the region where J exists (√γ·ρ(A+BK) ≥ 1) is halved until it does not, at most 60
// times; the trace then shows the policy unchanged, and the summary's message counts those
// updates. Every policy of the trace has a finite J.
#ifndef NATGRAD_LEARNERS_TRUE_GRADIENT_LEARNER_H_
#define NATGRAD_LEARNERS_TRUE_GRADIENT_LEARNER_H_

#include <vector>

#include "natgrad/learners/step_rule.h"
#include "natgrad/learners/trace.h"

namespace natgrad {

enum class TrueGradient { kVanilla, kNatural };

// @throws std::invalid_argument if J(θ_0) does not exist or `update_samples` decreases.
LearnerSummary RunTrueGradient(const LinearQuadraticSystem& system,
                               const GaussianLinearPolicy& initial, TrueGradient kind,
                               const StepRule& step, const std::vector<long long>& update_samples,
                               double seconds_per_sample);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_TRUE_GRADIENT_LEARNER_H_
