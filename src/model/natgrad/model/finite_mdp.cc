#include "natgrad/model/finite_mdp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr double kStochasticTolerance = 1e-10;  // |row sum − 1|

}  // namespace

FiniteMdp::FiniteMdp(std::vector<Transitions> transitions, Eigen::MatrixXd costs,
                     Eigen::VectorXd start, double gamma, std::vector<Eigen::Index> terminal)
    : transitions_(std::move(transitions)),
      costs_(std::move(costs)),
      start_(std::move(start)),
      gamma_(gamma),
      terminal_states_(std::move(terminal)) {
  const Eigen::Index S = costs_.rows(), A = costs_.cols();
  if (S < 1 || A < 1) throw std::invalid_argument("costs must be S×A with S, A >= 1");
  if (static_cast<Eigen::Index>(transitions_.size()) != A) {
    throw std::invalid_argument("transitions: need one matrix per action (" + std::to_string(A) +
                                "), got " + std::to_string(transitions_.size()));
  }
  RequireFinite("costs", costs_);
  for (Eigen::Index a = 0; a < A; ++a) {
    const Transitions& P = transitions_[a];
    const std::string field = "transitions[" + std::to_string(a) + "]";
    if (P.rows() != S || P.cols() != S) {
      throw std::invalid_argument(field + " must be " + std::to_string(S) + "x" +
                                  std::to_string(S) + ", got " + std::to_string(P.rows()) + "x" +
                                  std::to_string(P.cols()));
    }
    for (Eigen::Index s = 0; s < S; ++s) {
      double sum = 0.0;
      for (Transitions::InnerIterator it(P, s); it; ++it) {
        if (!(it.value() >= 0.0) || !std::isfinite(it.value())) {
          throw std::invalid_argument(
              field + " row " + std::to_string(s) +
              " has an entry that is negative or not finite: " + FormatNumber(it.value()));
        }
        sum += it.value();
      }
      if (std::abs(sum - 1.0) > kStochasticTolerance) {
        throw std::invalid_argument(field + " row " + std::to_string(s) +
                                    " must sum to 1, sums to " + FormatNumber(sum));
      }
    }
  }
  RequireShape("start", start_, S, 1);
  for (Eigen::Index s = 0; s < S; ++s) {
    if (!(std::isfinite(start_(s)) && start_(s) >= 0.0)) {
      throw std::invalid_argument("start[" + std::to_string(s) + "] = " + FormatNumber(start_(s)) +
                                  " must be a probability, finite and >= 0");
    }
  }
  if (std::abs(start_.sum() - 1.0) > kStochasticTolerance) {
    throw std::invalid_argument("start must be a probability vector (>= 0, sum 1), sums to " +
                                FormatNumber(start_.sum()));
  }
  if (!(gamma_ > 0.0 && gamma_ < 1.0)) {
    throw std::invalid_argument("gamma must lie in (0, 1), got " + FormatNumber(gamma_));
  }
  RequireTerminalStates();
}

void FiniteMdp::RequireTerminalStates() {
  const Eigen::Index S = state_count();
  is_terminal_.assign(static_cast<std::size_t>(S), false);
  std::sort(terminal_states_.begin(), terminal_states_.end());
  for (const Eigen::Index s : terminal_states_) {
    const std::string name = "terminal state " + std::to_string(s);
    if (s < 0 || s >= S) {
      throw std::invalid_argument(name + " must be a state in [0, " + std::to_string(S) + ")");
    }
    if (is_terminal_[static_cast<std::size_t>(s)]) {
      throw std::invalid_argument(name + " is listed twice");
    }
    is_terminal_[static_cast<std::size_t>(s)] = true;
    for (Eigen::Index a = 0; a < action_count(); ++a) {
      // Rows are stochastic already: P(s|s, a) = 1 leaves no mass elsewhere.
      if (std::abs(transitions_[a].coeff(s, s) - 1.0) > kStochasticTolerance) {
        throw std::invalid_argument(name + " must be absorbing: transitions[" + std::to_string(a) +
                                    "] row " + std::to_string(s) + " needs P(s|s, a) = 1, got " +
                                    FormatNumber(transitions_[a].coeff(s, s)));
      }
      if (costs_(s, a) != 0.0) {
        throw std::invalid_argument(name + " must cost nothing: costs[" + std::to_string(s) + "][" +
                                    std::to_string(a) + "] = " + FormatNumber(costs_(s, a)) +
                                    ", need 0");
      }
    }
  }
}

GibbsPolicy::GibbsPolicy(Eigen::Index states, Eigen::Index actions, Eigen::MatrixXd features,
                         Eigen::VectorXd theta)
    : states_(states), actions_(actions), features_(std::move(features)), theta_(std::move(theta)) {
  RequireCount("states S", states);
  RequireCount("actions A", actions);
  const Eigen::Index rows = CheckedSize("features' rows S·A", states, actions);
  if (features_.rows() != rows || features_.cols() < 1) {
    throw std::invalid_argument("features must have S·A = " + std::to_string(rows) +
                                " rows (row s·A + a is phi(s, a)) and >= 1 column, got " +
                                std::to_string(features_.rows()) + "x" +
                                std::to_string(features_.cols()));
  }
  if (theta_.size() != features_.cols()) {
    throw std::invalid_argument("theta must have " + std::to_string(features_.cols()) +
                                " entries, one per feature column, got " +
                                std::to_string(theta_.size()));
  }
  RequireFinite("features", features_);
  RequireFinite("theta", theta_);
}

GibbsPolicy GibbsPolicy::WithTheta(Eigen::VectorXd theta) const {
  return GibbsPolicy(states_, actions_, features_, std::move(theta));
}

Eigen::VectorXd GibbsPolicy::Probabilities(Eigen::Index s) const {
  const Eigen::VectorXd logits = features_.middleRows(s * actions_, actions_) * theta_;
  const Eigen::VectorXd weights = (logits.array() - logits.maxCoeff()).exp();
  return weights / weights.sum();
}

Eigen::MatrixXd GibbsPolicy::Scores(Eigen::Index s) const {
  const auto phi = features_.middleRows(s * actions_, actions_);
  return (phi.rowwise() - (phi.transpose() * Probabilities(s)).transpose()).transpose();
}

}  // namespace natgrad
