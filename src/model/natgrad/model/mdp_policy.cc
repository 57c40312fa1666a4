#include "natgrad/model/mdp_policy.h"

#include <stdexcept>
#include <string>

#include "natgrad/model/finite_mdp.h"

namespace natgrad {

Eigen::VectorXd MdpPolicy::Score(Eigen::Index state, Eigen::Index action) const {
  return Scores(state).col(action);
}

void RequirePolicyFits(const FiniteMdp& mdp, const MdpPolicy& policy) {
  if (policy.state_count() != mdp.state_count() || policy.action_count() != mdp.action_count()) {
    throw std::invalid_argument("policy has " + std::to_string(policy.state_count()) +
                                " states and " + std::to_string(policy.action_count()) +
                                " actions, the MDP " + std::to_string(mdp.state_count()) + " and " +
                                std::to_string(mdp.action_count()));
  }
}

}  // namespace natgrad
