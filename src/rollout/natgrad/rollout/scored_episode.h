// An episode as the likelihood-ratio estimators see it, whatever the policy: per step the
// score ∇log π_t = ∇_θ log π(u_t|x_t) and the discounted cost γ^t c_t. Samplers of policies
// other than the Gaussian linear one (finite MDPs, movement primitives) produce it directly.
#ifndef NATGRAD_ROLLOUT_SCORED_EPISODE_H_
#define NATGRAD_ROLLOUT_SCORED_EPISODE_H_

#include <Eigen/Core>

namespace natgrad {

struct EpisodeScores {
  Eigen::MatrixXd scores;            // column t: ∇log π(u_t|x_t), t = 0 … N
  Eigen::VectorXd discounted_costs;  // γ^t c_t
  // φ(x_0), features of the start state for eNAC's start-state baseline: the quadratic
  // monomials and 1 of x_0 for LQ episodes (ScoreEpisode); empty where the sampler has none.
  Eigen::VectorXd start_features;
};

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_SCORED_EPISODE_H_
