// The search direction of an episodic actor's update, the one step every episodic learner
// shares (the cart-pole's in learners/episodic_learner.h, the movement primitives' in
// dmp/reaching_learner.h): from each batch of scored episodes of the current policy,
//
//   kEnac:      Table 2's natural gradient w; its critic keeps A and b across updates, adds
//               the batch (steps 4.1–4.2), solves (4.3) and then forgets with β (5.2);
//   kReinforce: episodic REINFORCE's ĝ of the batch, leave-one-out optimal baselines;
//   kGpomdp:    GPOMDP's ĝ of the batch (eq. 12), leave-one-out optimal baselines.
#ifndef NATGRAD_ESTIMATORS_EPISODIC_DIRECTION_H_
#define NATGRAD_ESTIMATORS_EPISODIC_DIRECTION_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/rollout/scored_episode.h"

namespace natgrad {

enum class EpisodicMethod { kEnac, kReinforce, kGpomdp };

class EpisodicDirection {
 public:
  // `baseline` and β are eNAC's. @throws std::invalid_argument if parameter_count < 1 or
  //   β ∉ [0, 1].
  EpisodicDirection(EpisodicMethod method, Eigen::Index parameter_count, EnacBaseline baseline,
                    double beta);

  // The direction from one batch, whose discounted costs include γ^t.
  // @throws std::invalid_argument as the estimators (a batch of < 2 episodes for REINFORCE's
  //   and GPOMDP's baselines, episodes of another parameter count).
  Eigen::VectorXd Next(const std::vector<EpisodeScores>& batch, double gamma);

 private:
  EpisodicMethod method_;
  EpisodicNacCritic critic_;
  double beta_;
};

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_EPISODIC_DIRECTION_H_
