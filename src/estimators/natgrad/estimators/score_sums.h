// Per-episode score sums shared by the likelihood-ratio estimators:
// ∇log π_t = ∇_θ log π(u_t|x_t) and discounted costs γ^t c_t of each episode.
#ifndef NATGRAD_ESTIMATORS_SCORE_SUMS_H_
#define NATGRAD_ESTIMATORS_SCORE_SUMS_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/parameterised_gaussian_policy.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/scored_episode.h"

namespace natgrad {

// @throws std::invalid_argument if the policy does not fit the episode's states and actions.
EpisodeScores ScoreEpisode(const Episode& episode, const GaussianLinearPolicy& policy,
                           double gamma);
EpisodeScores ScoreEpisode(const Episode& episode, const ParameterisedGaussianPolicy& policy,
                           double gamma);

// @throws std::invalid_argument if `episodes` is empty, the episodes differ in length, or the
//   policy does not fit their states and actions.
std::vector<EpisodeScores> ScoreEpisodes(const std::vector<Episode>& episodes,
                                         const GaussianLinearPolicy& policy, double gamma);

// ψ = Σ_t γ^t ∇log π_t, eNAC's score sum (Table 2, step 4.1).
Eigen::VectorXd DiscountedScoreSum(const EpisodeScores& scored, double gamma);

// @throws std::invalid_argument unless `scored` is non-empty, every episode has as many score
//   columns as discounted costs, and all share one parameter count. Lengths may differ: an
//   episode that reached a terminal state has fewer steps.
void RequireScoredEpisodes(const std::vector<EpisodeScores>& scored);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_SCORE_SUMS_H_
