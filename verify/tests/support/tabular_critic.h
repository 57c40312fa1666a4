// NAC's critic (Table 1) fed by a finite MDP's continuing stream with tabular value features
// φ(s) = e_s: the loop the MDP critic tests share.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_TABULAR_CRITIC_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_TABULAR_CRITIC_H_

#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad::testing {

// Feeds `transitions` transitions from a start state s_0 ~ p(s_0) of the sampler's MDP, whose
// policy is `policy`, to a critic with one value feature per state.
inline void FeedTabularCritic(LstdqCritic& critic, const MdpSampler& sampler,
                              const GibbsPolicy& policy, int transitions, RandomEngine& engine) {
  const Eigen::Index states = policy.state_count();
  Eigen::Index s = sampler.StartState(engine);
  for (int t = 0; t < transitions; ++t) {
    const MdpTransition step = sampler.Step(s, engine);
    critic.Update(Eigen::VectorXd::Unit(states, s), policy.Score(s, step.action), step.cost,
                  Eigen::VectorXd::Unit(states, step.next_state));
    s = step.next_state;
  }
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_TABULAR_CRITIC_H_
