#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {

PolicyChain MakePolicyChain(const FiniteMdp& mdp, const MdpPolicy& policy) {
  RequirePolicyFits(mdp, policy);
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count();
  PolicyChain chain;
  chain.pi.resize(S, A);
  for (Eigen::Index s = 0; s < S; ++s) {
    const Eigen::VectorXd pi = policy.Probabilities(s);
    RequireDistribution(pi, A, s);
    chain.pi.row(s) = pi.transpose();
  }
  FiniteMdp::Transitions P(S, S);
  for (Eigen::Index a = 0; a < A; ++a) P += chain.pi.col(a).asDiagonal() * mdp.P(a);
  chain.P = Eigen::SparseMatrix<double>(P);
  chain.c = chain.pi.cwiseProduct(mdp.costs()).rowwise().sum();
  return chain;
}

}  // namespace natgrad::reference
