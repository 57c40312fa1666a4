#include "natgrad/learners/step_rule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natgrad/model/matrix_checks.h"

namespace natgrad {

Eigen::VectorXd StepFor(const StepRule& rule, const GaussianLinearPolicy& policy,
                        const Eigen::VectorXd& direction, const Eigen::MatrixXd& fisher) {
  if (direction.size() != policy.ParameterCount() || !(rule.size > 0.0) ||
      !(rule.max_eta_step > 0.0)) {
    throw std::invalid_argument("step rule: direction size or step size invalid");
  }
  Eigen::VectorXd step = rule.size * direction;
  if (rule.kind == StepRule::Kind::kFisherNormalised) {
    const double metric = direction.dot(fisher * direction);
    if (!(metric > 0.0)) {
      throw std::invalid_argument("Fisher-normalised step needs dᵀFd > 0, got " +
                                  FormatNumber(metric));
    }
    step /= std::sqrt(metric);
  }
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    double& eta_step = step(policy.EtaIndex(i));
    eta_step = std::clamp(eta_step, -rule.max_eta_step, rule.max_eta_step);
  }
  return step;
}

}  // namespace natgrad
