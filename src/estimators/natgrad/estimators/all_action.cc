#include "natgrad/estimators/all_action.h"

#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

Eigen::MatrixXd AllActionFisher(const std::vector<Eigen::VectorXd>& states,
                                const Eigen::VectorXd& weights,
                                const GaussianLinearPolicy& policy) {
  if (static_cast<Eigen::Index>(states.size()) != weights.size() || states.empty()) {
    throw std::invalid_argument("AllActionFisher: " + std::to_string(states.size()) +
                                " states and " + std::to_string(weights.size()) + " weights");
  }
  if (weights.minCoeff() < 0.0 || !(weights.sum() > 0.0)) {
    throw std::invalid_argument("AllActionFisher: weights must be >= 0 and not all zero");
  }
  // F(θ, x) is quadratic in x: average the second moment, then build F once.
  const Eigen::Index n = policy.state_dim();
  Eigen::MatrixXd moment = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < states.size(); ++i) {
    moment.noalias() += weights(i) * states[i] * states[i].transpose();
  }
  return policy.StateMomentFisher(moment / weights.sum(), 1.0);
}

Eigen::MatrixXd AllActionFisher(const std::vector<Episode>& episodes,
                                const GaussianLinearPolicy& policy, double gamma) {
  std::vector<Eigen::VectorXd> states;
  std::vector<double> weights;
  for (const Episode& e : episodes) {
    double discount = 1.0;
    for (std::size_t t = 0; t < e.costs.size(); ++t, discount *= gamma) {
      states.push_back(e.states[t]);
      weights.push_back(discount);
    }
  }
  return AllActionFisher(states, Eigen::Map<const Eigen::VectorXd>(weights.data(), weights.size()),
                         policy);
}

Eigen::VectorXd GradientFromCompatibleWeights(const Eigen::MatrixXd& fisher,
                                              const Eigen::VectorXd& w, double gamma) {
  if (!(gamma < 1.0) || fisher.cols() != w.size() || fisher.rows() != w.size()) {
    throw std::invalid_argument("GradientFromCompatibleWeights needs gamma < 1 (got " +
                                FormatNumber(gamma) + ") and a square F of w's size");
  }
  return fisher * w / (1.0 - gamma);
}

}  // namespace natgrad
