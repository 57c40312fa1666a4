// The verdict tests' finite MDP: a random one of 10 states, 3 actions and 4 features (the
// problem, calibration, control-variate and verdict tests, and the verdict benchmark).
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_TEN_STATE_MDP_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_TEN_STATE_MDP_H_

#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_mdp.h"

namespace natgrad::testing {

// Provenance: verify::DrawRandomMdp, 10 states, 3 actions, 4 features, branching 3, seed 31;
// with `terminal` > 0 its last states made terminal (the same draws for the others).
inline verify::RandomMdp TenStateMdp(double gamma = 0.9, Eigen::Index terminal = 0) {
  RandomEngine engine = RandomStream(31, 0);
  return verify::DrawRandomMdp({.states = 10,
                                .actions = 3,
                                .features = 4,
                                .branching = 3,
                                .gamma = gamma,
                                .terminal = terminal},
                               engine);
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_TEN_STATE_MDP_H_
