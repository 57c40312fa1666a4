// Random finite MDPs valid by construction, for tests and property tests: `branching`
// successors per (s, a) with weights 0.1 + U(0, 1) normalised (rows sum to one), costs U(0, 1),
// a start distribution spread over all states, and a Gibbs policy with standard-normal
// features and parameters. With `terminal` > 0 the last `terminal` states are made terminal
// (absorbing at zero cost, finite_mdp.h) after the same draws: every other state's transitions
// and costs are those of the MDP drawn without them.
#ifndef NATGRAD_VERIFY_RANDOM_MDP_H_
#define NATGRAD_VERIFY_RANDOM_MDP_H_

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad::verify {

struct RandomMdp {
  FiniteMdp mdp;
  GibbsPolicy policy;
};

struct RandomMdpOptions {
  Eigen::Index states = 10, actions = 3, features = 4;
  int branching = 3;
  double gamma = 0.9;
  Eigen::Index terminal = 0;

  // @throws std::invalid_argument naming the field: sizes and branching ≥ 1, γ ∈ (0, 1),
  //   0 ≤ terminal < states.
  void Validate() const;
};

// @throws std::invalid_argument as RandomMdpOptions::Validate.
RandomMdp DrawRandomMdp(const RandomMdpOptions& options, RandomEngine& engine);

// The same MDP with its last `count` states made terminal: their transitions self-loops, their
// costs 0, every other state's as they were (the generators' terminal states).
// @throws std::invalid_argument unless 0 ≤ count < S.
FiniteMdp WithLastStatesTerminal(const FiniteMdp& mdp, Eigen::Index count);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RANDOM_MDP_H_
