#include "natgrad/reference/finite_mdp_reference.h"

#include <stdexcept>
#include <string>

#include "natgrad/math/fisher_solve.h"
#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {

FiniteMdpReference::FiniteMdpReference(const FiniteMdp& mdp, const GibbsPolicy& policy,
                                       const SparseSystemFactory& solver)
    : gamma_(mdp.gamma()) {
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();
  const PolicyChain chain = MakePolicyChain(mdp, policy);
  const Eigen::MatrixXd& pi = chain.pi;

  Eigen::SparseMatrix<double> identity(S, S);
  identity.setIdentity();
  const std::unique_ptr<SparseSystem> system =
      solver(identity - gamma_ * chain.P, "finite MDP's I − γP_π");
  V_ = system->Solve(chain.c);
  const Eigen::VectorXd occupancy = system->SolveTransposed(mdp.start());
  d_ = (1.0 - gamma_) * occupancy;
  J_ = mdp.start().dot(V_);

  Q_.resize(S, A);
  for (Eigen::Index a = 0; a < A; ++a) Q_.col(a) = mdp.costs().col(a) + gamma_ * (mdp.P(a) * V_);

  gradient_ = Eigen::VectorXd::Zero(k);
  fisher_ = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index s = 0; s < S; ++s) {
    if (occupancy(s) == 0.0) continue;
    const Eigen::MatrixXd scores = policy.Scores(s);  // k×A
    const Eigen::VectorXd weights = pi.row(s).transpose();
    gradient_.noalias() += occupancy(s) * scores * weights.cwiseProduct(Q_.row(s).transpose());
    fisher_.noalias() += d_(s) * scores * weights.asDiagonal() * scores.transpose();
  }
}

Eigen::VectorXd FiniteMdpReference::NaturalGradient() const {
  return SolveFisherSystem(fisher_, gradient_, "finite MDP");
}

}  // namespace natgrad::reference
