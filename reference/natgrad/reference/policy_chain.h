// The Markov chain a policy induces on a finite MDP, shared by the discounted, episodic
// and average-cost references: π(a|s) as an S×A matrix, P_π = Σ_a diag(π(a|·)) P_a (sparse)
// and c_π(s) = Σ_a π(a|s) c(s, a).
#ifndef NATGRAD_REFERENCE_POLICY_CHAIN_H_
#define NATGRAD_REFERENCE_POLICY_CHAIN_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "natgrad/model/finite_mdp.h"

namespace natgrad::reference {

struct PolicyChain {
  Eigen::MatrixXd pi;
  Eigen::SparseMatrix<double> P;
  Eigen::VectorXd c;
};

// @throws std::invalid_argument as RequirePolicyFits, or as RequireDistribution for a state's
//   π(·|s) (mdp_policy.h): a user's class is checked here, once, for every reference.
PolicyChain MakePolicyChain(const FiniteMdp& mdp, const MdpPolicy& policy);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_POLICY_CHAIN_H_
