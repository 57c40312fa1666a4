// The exact distribution of each step of a policy (any MdpPolicy) on a finite MDP: with the
// chain P_π and c_π of policy_chain.h,
//
//   p_0 = p(s_0),  p_{t+1} = P_πᵀ p_t;   E[c_t] = p_tᵀ c_π   (undiscounted)
//
// what a sampler of the model must reproduce step by step (the sampler check,
// natgrad/verify/sampler_check.h). Σ_t γ^t E[c_t] is EpisodicMdpReference's J_N. A terminal
// state is absorbing at zero cost: Pr(s_t = τ) is the chance the episode has ended at τ by step
// t, and such an episode's cost at t is 0.
#ifndef NATGRAD_REFERENCE_MDP_STEP_DISTRIBUTIONS_H_
#define NATGRAD_REFERENCE_MDP_STEP_DISTRIBUTIONS_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"

namespace natgrad::reference {

struct StepDistribution {
  Eigen::VectorXd state;       // Pr(s_t = s), S entries
  double expected_cost = 0.0;  // E[c_t], undiscounted
};

// Steps t = 0 … N, (N + 1)·S numbers. @throws std::invalid_argument if N < 0, (N + 1)·S
//   exceeds EpisodicMdpReference::kMostEntries, or the policy does not fit the MDP.
std::vector<StepDistribution> MdpStepDistributions(const FiniteMdp& mdp, const MdpPolicy& policy,
                                                   int horizon);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_MDP_STEP_DISTRIBUTIONS_H_
