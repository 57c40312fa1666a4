// Step sizes of the actor updates θ ← θ − Δθ (costs are minimised), for a search direction d
// (a vanilla or natural gradient estimate):
//
//   kFixed:            Δθ = α·d;
//   kFisherNormalised: Δθ = ε·d/√(dᵀF d), a step of fixed length ε in the Fisher metric
//                      (Amari 1998; Peters & Schaal 2008), with F the all-action estimate
//                      of eq. 18 or the closed form.
//
// Either way, each η_i moves by at most `max_eta_step`: F_ηη = 2(σ'/σ)² vanishes as σ
// saturates, so an unguarded natural step in η can be arbitrarily large (docs/learners.md).
#ifndef NATGRAD_LEARNERS_STEP_RULE_H_
#define NATGRAD_LEARNERS_STEP_RULE_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"

namespace natgrad {

struct StepRule {
  enum class Kind { kFixed, kFisherNormalised };
  Kind kind = Kind::kFisherNormalised;
  double size = 0.5;          // α or ε
  double max_eta_step = 1.0;  // bound on each |Δη_i|
};

// Δθ for direction d. @throws std::invalid_argument if sizes differ, the size is not > 0, or a
//   normalised step meets dᵀFd ≤ 0.
Eigen::VectorXd StepFor(const StepRule& rule, const GaussianLinearPolicy& policy,
                        const Eigen::VectorXd& direction, const Eigen::MatrixXd& fisher);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_STEP_RULE_H_
