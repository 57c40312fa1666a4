// The three-state, two-action MDP of the paper's footnote 2 (Baxter, Bartlett & Weaver 2001,
// "Experiments with infinite-horizon, policy-gradient estimation", as coded in Aberdeen's
// libpg, simulators/ThreeState), under the average criterion. States A, B, C (0, 1, 2):
//
//   action a1 (0): A → (0.2, 0.8, 0), B → (0.8, 0, 0.2), C → (0.2, 0.8, 0)
//   action a2 (1): A → (0.8, 0.2, 0), B → (0.2, 0, 0.8), C → (0.8, 0.2, 0)
//   rewards on arrival r(A) = 1, r(B) = −1, r(C) = 8;
//   features φ(A) = (12, 6)/18, φ(B) = (6, 12)/18, φ(C) = (5, 5)/18,
//   policy P(a1|s) = 1/(1 + exp(−θᵀφ(s))) (the Gibbs policy with φ(s, a1) = φ(s), φ(s, a2) = 0).
//
// natgrad minimises costs: c(s, a) = −Σ_s' P_a(s, s') r(s'), the expected reward of the state
// the transition arrives at, negated, so that the average cost is −η and GPOMDP's biased target
// ∇_β of AverageCostMdpReference is −(Baxter & Bartlett's π_θᵀ(∇P)J_β); angles are unchanged.
// The start distribution (uniform) and γ (0.95) of FiniteMdp do not enter the average criterion.
#ifndef NATGRAD_MODEL_BAXTER_THREE_STATE_H_
#define NATGRAD_MODEL_BAXTER_THREE_STATE_H_

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"

namespace natgrad {

FiniteMdp BaxterThreeStateMdp();

// The rewards on arrival, r(A), r(B), r(C).
Eigen::Vector3d BaxterThreeStateRewards();

// @throws std::invalid_argument unless θ has 2 finite entries.
GibbsPolicy BaxterThreeStatePolicy(const Eigen::VectorXd& theta);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_BAXTER_THREE_STATE_H_
