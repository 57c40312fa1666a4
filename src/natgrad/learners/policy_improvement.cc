#include "natgrad/learners/policy_improvement.h"

#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {

GaussianLinearPolicy ImprovePolicy(const LinearQuadraticSystem& system,
                                   const GaussianLinearPolicy& policy, const Eigen::VectorXd& w) {
  if (w.size() != policy.ParameterCount()) {
    throw std::invalid_argument("policy improvement: w has " + std::to_string(w.size()) +
                                " entries, the policy " + std::to_string(policy.ParameterCount()) +
                                " parameters");
  }
  const reference::DiscountedLqReference ref(system, policy);
  const Eigen::Index m = policy.action_dim(), n = policy.state_dim();
  const Eigen::MatrixXd H =
      system.R() + system.gamma() * system.B().transpose() * ref.P() * system.B();
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(H);
  if (!lu.isInvertible()) {
    throw std::invalid_argument("policy improvement: R + gamma B^T P B is singular");
  }
  const Eigen::VectorXd sigma = policy.Sigma();
  Eigen::MatrixXd E(m, n);
  for (Eigen::Index i = 0; i < m; ++i) {
    E.row(i) = w.segment(GaussianLinearPolicy::GainIndex(i, 0, n), n).transpose() /
               (2.0 * sigma(i) * sigma(i));
  }
  return GaussianLinearPolicy(policy.K() - lu.solve(E), policy.eta(), policy.sigma_min());
}

}  // namespace natgrad
