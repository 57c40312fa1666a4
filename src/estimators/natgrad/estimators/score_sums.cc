#include "natgrad/estimators/score_sums.h"

#include <stdexcept>
#include <string>

#include "natgrad/estimators/quadratic_features.h"

namespace natgrad {

namespace {

template <class Policy>
EpisodeScores ScoreWith(const Episode& e, const Policy& policy, double gamma) {
  const Eigen::Index steps = static_cast<Eigen::Index>(e.costs.size());
  EpisodeScores s{.scores = Eigen::MatrixXd(policy.ParameterCount(), steps),
                  .discounted_costs = Eigen::VectorXd(steps),
                  .start_features = QuadraticFeatures(e.states.front())};
  double discount = 1.0;
  for (Eigen::Index t = 0; t < steps; ++t, discount *= gamma) {
    s.scores.col(t) = policy.Score(e.states[t], e.actions[t]);
    s.discounted_costs(t) = discount * e.costs[t];
  }
  return s;
}

}  // namespace

EpisodeScores ScoreEpisode(const Episode& e, const GaussianLinearPolicy& policy, double gamma) {
  return ScoreWith(e, policy, gamma);
}

EpisodeScores ScoreEpisode(const Episode& e, const ParameterisedGaussianPolicy& policy,
                           double gamma) {
  return ScoreWith(e, policy, gamma);
}

std::vector<EpisodeScores> ScoreEpisodes(const std::vector<Episode>& episodes,
                                         const GaussianLinearPolicy& policy, double gamma) {
  if (episodes.empty()) throw std::invalid_argument("an estimator needs at least one episode");
  const std::size_t steps = episodes.front().costs.size();
  std::vector<EpisodeScores> result;
  result.reserve(episodes.size());
  for (const Episode& e : episodes) {
    if (e.costs.size() != steps) {
      throw std::invalid_argument("episodes must share one horizon: " + std::to_string(steps) +
                                  " and " + std::to_string(e.costs.size()) + " steps");
    }
    result.push_back(ScoreEpisode(e, policy, gamma));
  }
  return result;
}

Eigen::VectorXd DiscountedScoreSum(const EpisodeScores& scored, double gamma) {
  Eigen::VectorXd psi = Eigen::VectorXd::Zero(scored.scores.rows());
  double discount = 1.0;
  for (Eigen::Index t = 0; t < scored.scores.cols(); ++t, discount *= gamma) {
    psi += discount * scored.scores.col(t);
  }
  return psi;
}

void RequireScoredEpisodes(const std::vector<EpisodeScores>& scored) {
  if (scored.empty()) throw std::invalid_argument("an estimator needs at least one episode");
  const Eigen::Index p = scored.front().scores.rows();
  for (std::size_t e = 0; e < scored.size(); ++e) {
    const EpisodeScores& s = scored[e];
    if (s.scores.rows() != p || s.discounted_costs.size() != s.scores.cols()) {
      throw std::invalid_argument(
          "scored episode " + std::to_string(e) + " must have " + std::to_string(p) +
          " parameters and one score column per cost, got " + std::to_string(s.scores.rows()) +
          " × " + std::to_string(s.scores.cols()) + " scores with " +
          std::to_string(s.discounted_costs.size()) + " costs");
    }
  }
}

}  // namespace natgrad
