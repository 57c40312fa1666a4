// A three-state, two-action chain in the spirit of the MDP of the paper's footnote 2 (Baxter,
// Bartlett & Weaver 2001, "Experiments with infinite-horizon, policy-gradient estimation"):
// that paper's exact transition probabilities and rewards are not reproduced here. States
// 0, 1, 2 in a row; action `right` moves one state right with probability 0.8 (else stays),
// `left` one state left with probability 0.8 (else stays), both blocked at the ends; cost 1
// per step outside state 2 and 0 in it; start uniform; γ = 0.95. The Gibbs policy has one
// parameter per state, θ_s, the preference for `right` (φ(s, right) = e_s, φ(s, left) = 0), so
// θ = 0 is the uniformly random policy and F is non-singular.
#ifndef NATGRAD_MODEL_THREE_STATE_CHAIN_H_
#define NATGRAD_MODEL_THREE_STATE_CHAIN_H_

#include "natgrad/model/finite_mdp.h"

namespace natgrad {

FiniteMdp ThreeStateChain(double gamma = 0.95);

// @throws std::invalid_argument unless θ has 3 finite entries.
GibbsPolicy ThreeStateChainPolicy(const Eigen::VectorXd& theta);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_THREE_STATE_CHAIN_H_
