#include "natgrad/model/tabular_mdp_policy.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

std::string StateAction(Eigen::Index s, Eigen::Index a) {
  return "(s, a) = (" + std::to_string(s) + ", " + std::to_string(a) + ")";
}

}  // namespace

TabularMdpPolicy::TabularMdpPolicy(Eigen::MatrixXd probabilities, Eigen::MatrixXd jacobian)
    : probabilities_(std::move(probabilities)), jacobian_(std::move(jacobian)) {
  const Eigen::Index S = probabilities_.rows(), A = probabilities_.cols();
  RequireCount("probabilities' rows S", S);
  RequireCount("probabilities' columns A", A);
  const Eigen::Index rows = CheckedSize("the Jacobian's rows S·A", S, A);
  if (jacobian_.rows() != rows || jacobian_.cols() < 1) {
    throw std::invalid_argument("the Jacobian must have S·A = " + std::to_string(rows) +
                                " rows (row s·A + a is the gradient of pi(a|s)) and >= 1 "
                                "column, one per parameter, got " +
                                std::to_string(jacobian_.rows()) + "x" +
                                std::to_string(jacobian_.cols()));
  }
  RequireFinite("probabilities", probabilities_);
  RequireFinite("the Jacobian", jacobian_);
  for (Eigen::Index s = 0; s < S; ++s) {
    RequireDistribution(probabilities_.row(s).transpose(), A, s);
    const auto gradients = jacobian_.middleRows(s * A, A);
    const Eigen::RowVectorXd drift = gradients.colwise().sum();
    const Eigen::RowVectorXd scale = gradients.cwiseAbs().colwise().sum();
    for (Eigen::Index p = 0; p < jacobian_.cols(); ++p) {
      if (std::abs(drift(p)) > kSumTolerance * scale(p)) {
        throw std::invalid_argument(
            "the gradients of pi(.|s) at state " + std::to_string(s) +
            " must sum to 0 over the "
            "actions (the probabilities sum to 1 at every theta); parameter " +
            std::to_string(p) + " sums to " + FormatNumber(drift(p)));
      }
    }
    for (Eigen::Index a = 0; a < A; ++a) {
      if (probabilities_(s, a) == 0.0 && !gradients.row(a).isZero(0.0)) {
        throw std::invalid_argument(
            "pi(a|s) = 0 at " + StateAction(s, a) +
            " but its gradient is not 0: a probability "
            "at its bound 0 has zero gradient where pi is differentiable (the score would be "
            "infinite)");
      }
    }
  }
}

Eigen::VectorXd TabularMdpPolicy::Probabilities(Eigen::Index s) const {
  return probabilities_.row(s).transpose();
}

Eigen::MatrixXd TabularMdpPolicy::Scores(Eigen::Index s) const {
  const Eigen::Index A = action_count();
  Eigen::MatrixXd scores = jacobian_.middleRows(s * A, A).transpose();
  for (Eigen::Index a = 0; a < A; ++a) {
    const double p = probabilities_(s, a);
    scores.col(a) =
        p > 0.0 ? Eigen::VectorXd(scores.col(a) / p) : Eigen::VectorXd::Zero(scores.rows());
  }
  return scores;
}

TabularMdpPolicy Tabulate(const MdpPolicy& policy) {
  const Eigen::Index S = policy.state_count(), A = policy.action_count();
  Eigen::MatrixXd probabilities(S, A), jacobian(CheckedSize("S·A", S, A), policy.ParameterCount());
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::VectorXd pi = policy.Probabilities(s);
    probabilities.row(s) = pi.transpose();
    jacobian.middleRows(s * A, A) = (policy.Scores(s) * pi.asDiagonal()).transpose();
  }
  return TabularMdpPolicy(std::move(probabilities), std::move(jacobian));
}

}  // namespace natgrad
