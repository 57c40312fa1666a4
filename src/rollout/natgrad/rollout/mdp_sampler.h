// Sampling a policy (any MdpPolicy) on a finite MDP: s_0 ~ p(s_0), a_t ~ π(·|s_t), s_{t+1} ~
// P(·|s_t, a_t), cost c(s_t, a_t). Episodes come scored (∇log π(a_t|s_t) per step, γ^t c_t), ready
// for the estimators; the continuing stream feeds NAC's LSTD-Q critic. Draws use Boost.Random's
// uniform_01 on the run's engine (RandomStream), so one seed gives one sample path.
#ifndef NATGRAD_ROLLOUT_MDP_SAMPLER_H_
#define NATGRAD_ROLLOUT_MDP_SAMPLER_H_

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/rollout/scored_episode.h"

namespace natgrad {

struct MdpTransition {
  Eigen::Index state, action;
  double cost;
  Eigen::Index next_state;
};

class MdpSampler {
 public:
  // Keeps references: the MDP and the policy must outlive the sampler.
  // @throws std::invalid_argument if the policy's state or action count differs from the MDP's.
  MdpSampler(const FiniteMdp& mdp, const MdpPolicy& policy);

  Eigen::Index StartState(RandomEngine& engine) const;
  MdpTransition Step(Eigen::Index state, RandomEngine& engine) const;
  // Costs c_0 … c_{T−1} from s_0 ~ p(s_0), scored for the estimators with discount γ: T = N + 1,
  // or T ≤ N the step at which the episode reaches a terminal state s_T (T = 0 if s_0 is one).
  // With `path`, the same draws are also kept as states s_0 … s_T, actions and undiscounted
  // costs, each state and action index as a 1-vector. @throws std::invalid_argument if N < 0.
  EpisodeScores SampleEpisode(int horizon, double gamma, RandomEngine& engine,
                              Episode* path = nullptr) const;

 private:
  const FiniteMdp& mdp_;
  const MdpPolicy& policy_;
};

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_MDP_SAMPLER_H_
