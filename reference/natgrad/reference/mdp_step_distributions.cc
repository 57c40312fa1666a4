#include "natgrad/reference/mdp_step_distributions.h"

#include <stdexcept>
#include <string>

#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {

std::vector<StepDistribution> MdpStepDistributions(const FiniteMdp& mdp, const MdpPolicy& policy,
                                                   int horizon) {
  if (horizon < 0) {
    throw std::invalid_argument("an MDP's step distributions need N >= 0, got " +
                                std::to_string(horizon));
  }
  const auto S = static_cast<double>(mdp.state_count());
  if ((horizon + 1.0) * S > EpisodicMdpReference::kMostEntries) {
    throw std::invalid_argument(
        "an MDP's step distributions hold (N + 1)·S = " + std::to_string(horizon + 1) + "·" +
        std::to_string(mdp.state_count()) + " numbers, more than their 2^30 (8 GiB)");
  }
  const PolicyChain chain = MakePolicyChain(mdp, policy);
  const Eigen::SparseMatrix<double> P_transposed = chain.P.transpose();
  std::vector<StepDistribution> steps;
  steps.reserve(static_cast<std::size_t>(horizon) + 1);
  Eigen::VectorXd p = mdp.start();
  for (int t = 0; t <= horizon; ++t) {
    steps.push_back({.state = p, .expected_cost = p.dot(chain.c)});
    if (t < horizon) p = P_transposed * p;
  }
  return steps;
}

}  // namespace natgrad::reference
