// Step sizes of the actor updates θ ← θ − Δθ (costs are minimised), for a search direction d
// (a vanilla or natural gradient estimate):
//
//   kFixed:            Δθ = α·d;
//   kFisherNormalised: Δθ = ε·d/√(dᵀF d), a step of fixed length ε in the Fisher metric
//                      (Amari 1998; Peters & Schaal 2008), with F the all-action estimate
//                      of eq. 18 or the closed form.
//
// Then each η_i moves by at most `max_eta_step` and stays within ±kMaxAbsEta; last, if
// max_fisher_length > 0, a step longer than that in the Fisher metric is shortened to it
// (a trust region: a bounded step far from the optimum, α·d near it, where a fixed length
// would oscillate). The η guard exists because F_ηη = 2(σ'/σ)² vanishes as σ saturates, so an
// unguarded natural step in η can be arbitrarily large (η → ±10³⁴ was seen) and F_ηη underflows
// (docs/learners.md). In the result the η clamp applies to θ − Δθ.
#ifndef NATGRAD_LEARNERS_STEP_RULE_H_
#define NATGRAD_LEARNERS_STEP_RULE_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"

namespace natgrad {

// Beyond |η| = 30, σ is within 1e-13 of σ_min or σ_min + 1: J cannot tell the difference,
// while F_ηη = 2(σ'/σ)² ≥ 1e-27 stays representable.
inline constexpr double kMaxAbsEta = 30.0;

struct StepRule {
  enum class Kind { kFixed, kFisherNormalised };
  Kind kind = Kind::kFisherNormalised;
  double size = 0.5;               // α or ε
  double max_eta_step = 1.0;       // bound on each |Δη_i|
  double max_fisher_length = 0.0;  // bound on √(ΔθᵀFΔθ); 0 for none

  bool operator==(const StepRule&) const = default;
  // @throws std::invalid_argument naming the field (option_checks.h): size and max_eta_step
  //   finite and > 0, max_fisher_length in [0, ∞).
  void Validate() const;
};

// Δθ for direction d. @throws std::invalid_argument as Validate, if the direction does not
//   have one entry per parameter, or if a Fisher length is needed and dᵀFd ≤ 0.
Eigen::VectorXd StepFor(const StepRule& rule, const GaussianLinearPolicy& policy,
                        const Eigen::VectorXd& direction, const Eigen::MatrixXd& fisher);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_STEP_RULE_H_
