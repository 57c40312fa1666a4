// Per-episode estimates of F_N = Σ_t E[F(θ, x_t)] that the Fisher checks are tried on: two
// unbiased ones and a realistic bug.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_FISHER_ESTIMATES_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_FISHER_ESTIMATES_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/rollout/episode.h"

namespace natgrad::testing {

// Σ_t F(θ, x_t) (eq. 19 at each visited state): F_ηη is the same constant in every episode.
inline Eigen::MatrixXd SummedPointFisher(const Episode& e, const GaussianLinearPolicy& policy) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
  for (std::size_t t = 0; t < e.costs.size(); ++t) F += policy.PointFisher(e.states[t]);
  return F;
}

// Σ_t ∇log π_t ∇log π_tᵀ: the sampled form.
inline Eigen::MatrixXd SummedScoreOuterProducts(const Episode& e,
                                                const GaussianLinearPolicy& policy) {
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(policy.ParameterCount(), policy.ParameterCount());
  for (std::size_t t = 0; t < e.costs.size(); ++t) {
    const Eigen::VectorXd s = policy.Score(e.states[t], e.actions[t]);
    F += s * s.transpose();
  }
  return F;
}

// The bug: the gain block from (Σ_t x_t)(Σ_t x_t)ᵀ/σ² instead of Σ_t x_t x_tᵀ/σ² (one action).
inline Eigen::MatrixXd OuterProductOfStateSums(const Episode& e,
                                               const GaussianLinearPolicy& policy) {
  Eigen::MatrixXd F = SummedPointFisher(e, policy);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(policy.state_dim());
  for (std::size_t t = 0; t < e.costs.size(); ++t) sum += e.states[t];
  const double sigma = policy.Sigma()(0);
  F.topLeftCorner(policy.state_dim(), policy.state_dim()) = sum * sum.transpose() / (sigma * sigma);
  return F;
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_FISHER_ESTIMATES_H_
