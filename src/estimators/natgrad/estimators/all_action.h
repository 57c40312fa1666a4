// The all-action estimates (eq. 17–19): F(θ) = E_{d^π}[F(θ, x)] averaged over sampled states
// with the closed-form point Fisher F(θ, x) of eq. 19 (no actions needed), and the vanilla
// gradient recovered from compatible weights, ∇J = F w/(1−γ) (eq. 17 in natgrad's
// normalisation, docs/conventions.md).
#ifndef NATGRAD_ESTIMATORS_ALL_ACTION_H_
#define NATGRAD_ESTIMATORS_ALL_ACTION_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/rollout/episode.h"

namespace natgrad {

// Σ_i ω_i F(θ, x_i) / Σ_i ω_i. @throws std::invalid_argument if the sizes differ, a weight is
//   negative or all are zero.
Eigen::MatrixXd AllActionFisher(const std::vector<Eigen::VectorXd>& states,
                                const Eigen::VectorXd& weights, const GaussianLinearPolicy& policy);

// The same over episodes with the weights γ^t of d^π (x_0 … x_N of each episode).
Eigen::MatrixXd AllActionFisher(const std::vector<Episode>& episodes,
                                const GaussianLinearPolicy& policy, double gamma);

// ∇J = F w/(1−γ). @throws std::invalid_argument unless γ < 1 and the sizes agree.
Eigen::VectorXd GradientFromCompatibleWeights(const Eigen::MatrixXd& fisher,
                                              const Eigen::VectorXd& w, double gamma);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_ALL_ACTION_H_
