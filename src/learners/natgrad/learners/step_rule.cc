#include "natgrad/learners/step_rule.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"

namespace natgrad {

void StepRule::Validate() const {
  RequireOptionPositive("size", size);
  RequireOptionPositive("max_eta_step", max_eta_step);
  RequireOptionIn("max_fisher_length", max_fisher_length, 0.0, std::numeric_limits<double>::max());
}

Eigen::VectorXd StepFor(const StepRule& rule, const GaussianLinearPolicy& policy,
                        const Eigen::VectorXd& direction, const Eigen::MatrixXd& fisher) {
  rule.Validate();
  if (direction.size() != policy.ParameterCount()) {
    throw std::invalid_argument("a step needs a direction of " +
                                std::to_string(policy.ParameterCount()) + " entries, got " +
                                std::to_string(direction.size()));
  }
  const auto fisher_length = [&](const Eigen::VectorXd& v) {
    const double metric = v.dot(fisher * v);
    if (!(metric > 0.0)) {
      throw std::invalid_argument("a Fisher-metric step needs dᵀFd > 0, got " +
                                  FormatNumber(metric));
    }
    return std::sqrt(metric);
  };
  Eigen::VectorXd step = rule.size * direction;
  if (rule.kind == StepRule::Kind::kFisherNormalised) step /= fisher_length(direction);
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    double& eta_step = step(policy.EtaIndex(i));
    eta_step = std::clamp(eta_step, -rule.max_eta_step, rule.max_eta_step);
    const double eta = policy.eta()(i);
    eta_step = eta - std::clamp(eta - eta_step, -kMaxAbsEta, kMaxAbsEta);
  }
  // The trust region comes after the η guard, so that a saturated σ (whose natural step is
  // huge but clamped) does not use up the step length of K.
  if (rule.max_fisher_length > 0.0) {
    const double length = fisher_length(step);
    if (length > rule.max_fisher_length) step *= rule.max_fisher_length / length;
  }
  return step;
}

}  // namespace natgrad
