#include "natgrad/reference/average_cost_mdp_reference.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/math/fisher_solve.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/sparse_lu.h"

namespace natgrad::reference {

AverageCostMdpReference::AverageCostMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy)
    : mdp_(mdp), chain_(MakePolicyChain(mdp, policy)) {
  if (!mdp.terminal_states().empty()) {
    throw std::invalid_argument(
        "the average-cost reference needs a continuing MDP: state " +
        std::to_string(mdp.terminal_states().front()) +
        " is terminal (an absorbing state of zero cost makes every long-run average 0)");
  }
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();

  // M = I − P_π + 1e₀ᵀ: the identity, minus P_π, plus a column of ones at state 0.
  Eigen::SparseMatrix<double> M(S, S);
  M.setIdentity();
  M -= chain_.P;
  Eigen::SparseMatrix<double> ones_column(S, S);
  std::vector<Eigen::Triplet<double>> ones;
  for (Eigen::Index s = 0; s < S; ++s) ones.emplace_back(s, 0, 1.0);
  ones_column.setFromTriplets(ones.begin(), ones.end());
  M += ones_column;
  const SparseLu lu(M,
                    "average-cost MDP's I − P_π + 1e₀ᵀ (a policy whose chain has more than one "
                    "recurrent class has no unique average cost)");
  d_ = lu.SolveTransposed(Eigen::VectorXd::Unit(S, 0));
  const Eigen::VectorXd g = lu.Solve(chain_.c);  // (I − P_π)g = c_π − η1, g(0) = η
  eta_ = d_.dot(chain_.c);
  h_ = g - Eigen::VectorXd::Constant(S, d_.dot(g));

  Q_.resize(S, A);
  for (Eigen::Index a = 0; a < A; ++a) {
    Q_.col(a) = mdp.costs().col(a) - Eigen::VectorXd::Constant(S, eta_) + mdp.P(a) * h_;
  }
  scores_ = Eigen::MatrixXd::Zero(k, S * A);
  fisher_ = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index s = 0; s < S; ++s) {
    if (d_(s) == 0.0) continue;
    const Eigen::MatrixXd scores = policy.Scores(s);
    scores_.middleCols(s * A, A) = scores;
    fisher_.noalias() += d_(s) * scores * chain_.pi.row(s).asDiagonal() * scores.transpose();
  }
  gradient_ = ScoreWeighted(Q_);
}

Eigen::VectorXd AverageCostMdpReference::ScoreWeighted(const Eigen::MatrixXd& q) const {
  const Eigen::Index A = q.cols();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(scores_.rows());
  for (Eigen::Index s = 0; s < q.rows(); ++s) {
    if (d_(s) == 0.0) continue;
    sum.noalias() += d_(s) * scores_.middleCols(s * A, A) *
                     chain_.pi.row(s).transpose().cwiseProduct(q.row(s).transpose());
  }
  return sum;
}

Eigen::VectorXd AverageCostMdpReference::NaturalGradient() const {
  return SolveFisherSystem(fisher_, gradient_, "average-cost MDP");
}

Eigen::VectorXd AverageCostMdpReference::DiscountedTraceGradient(double beta) const {
  if (!(beta >= 0.0 && beta < 1.0)) {
    throw std::invalid_argument("GPOMDP's eligibility discount beta must lie in [0, 1), got " +
                                FormatNumber(beta));
  }
  const Eigen::Index S = mdp_.state_count(), A = mdp_.action_count();
  Eigen::SparseMatrix<double> I_minus_beta_P(S, S);
  I_minus_beta_P.setIdentity();
  I_minus_beta_P -= beta * chain_.P;
  const Eigen::VectorXd V_beta =
      SparseLu(I_minus_beta_P, "average-cost MDP's I − βP_π").Solve(chain_.c);
  Eigen::MatrixXd Q_beta(S, A);
  for (Eigen::Index a = 0; a < A; ++a) {
    Q_beta.col(a) = mdp_.costs().col(a) + beta * (mdp_.P(a) * V_beta);
  }
  return ScoreWeighted(Q_beta);
}

}  // namespace natgrad::reference
