#include "natgrad/learners/policy_improvement.h"

#include <stdexcept>
#include <string>

#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {

PolicyImprovement::PolicyImprovement(const LinearQuadraticSystem& system,
                                     const GaussianLinearPolicy& policy)
    : policy_(policy) {
  const reference::DiscountedLqReference ref(system, policy);
  curvature_.compute(system.R() + system.gamma() * system.B().transpose() * ref.P() * system.B());
  if (!curvature_.isInvertible()) {
    throw std::invalid_argument("policy improvement: R + gamma B^T P B is singular");
  }
}

GaussianLinearPolicy PolicyImprovement::Improve(const Eigen::VectorXd& w) const {
  if (w.size() != policy_.ParameterCount()) {
    throw std::invalid_argument("policy improvement: w has " + std::to_string(w.size()) +
                                " entries, the policy " + std::to_string(policy_.ParameterCount()) +
                                " parameters");
  }
  const Eigen::Index m = policy_.action_dim(), n = policy_.state_dim();
  const Eigen::VectorXd& sigma = policy_.Sigma();
  Eigen::MatrixXd E(m, n);
  for (Eigen::Index i = 0; i < m; ++i) {
    E.row(i) = w.segment(GaussianLinearPolicy::GainIndex(i, 0, n), n).transpose() /
               (2.0 * sigma(i) * sigma(i));
  }
  return GaussianLinearPolicy(policy_.K() - curvature_.solve(E), policy_.eta(),
                              policy_.sigma_min());
}

}  // namespace natgrad
