#include "natgrad/estimators/episodic_nac.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/math/matrix_checks.h"

namespace natgrad {

EpisodicNacCritic::EpisodicNacCritic(Eigen::Index parameter_count, EnacBaseline baseline)
    : parameter_count_(parameter_count), baseline_(baseline) {
  if (parameter_count < 1) {
    throw std::invalid_argument("eNAC needs at least one policy parameter, got " +
                                std::to_string(parameter_count));
  }
  if (baseline != EnacBaseline::kStartState) {
    const Eigen::Index d = parameter_count + (baseline == EnacBaseline::kConstant ? 1 : 0);
    A_ = Eigen::MatrixXd::Zero(d, d);
    b_ = Eigen::VectorXd::Zero(d);
  }
}

void EpisodicNacCritic::Add(const Episode& episode, const GaussianLinearPolicy& policy,
                            double gamma) {
  Add(ScoreEpisode(episode, policy, gamma), gamma);
}

void EpisodicNacCritic::Add(const EpisodeScores& scored, double gamma) {
  const Eigen::Index p = scored.scores.rows();
  if (p != parameter_count_ || scored.discounted_costs.size() != scored.scores.cols()) {
    throw std::invalid_argument("eNAC critic built for " + std::to_string(parameter_count_) +
                                " parameters got an episode of " + std::to_string(p) +
                                " parameters with " + std::to_string(scored.scores.cols()) +
                                " score columns and " +
                                std::to_string(scored.discounted_costs.size()) + " costs");
  }
  Eigen::VectorXd baseline_features;
  if (baseline_ == EnacBaseline::kConstant) baseline_features = Eigen::VectorXd::Ones(1);
  if (baseline_ == EnacBaseline::kStartState) {
    baseline_features = scored.start_features;
    if (A_.size() == 0 && baseline_features.size() > 0) {
      A_ = Eigen::MatrixXd::Zero(p + baseline_features.size(), p + baseline_features.size());
      b_ = Eigen::VectorXd::Zero(A_.rows());
    }
    if (baseline_features.size() == 0 || p + baseline_features.size() != A_.rows()) {
      throw std::invalid_argument(
          "eNAC's start-state baseline needs the same number of start "
          "features in every episode (at least one), got " +
          std::to_string(baseline_features.size()));
    }
  }
  Eigen::VectorXd phi(A_.rows());
  phi << DiscountedScoreSum(scored, gamma), baseline_features;
  A_.noalias() += phi * phi.transpose();
  b_ += phi * scored.discounted_costs.sum();
  episodes_ += 1.0;
}

void EpisodicNacCritic::Forget(double beta) {
  RequireInClosedInterval("forgetting factor beta", beta, 0.0, 1.0);
  A_ *= beta;
  b_ *= beta;
  episodes_ *= beta;
}

EpisodicNacSolution EpisodicNacCritic::Solve() const {
  if (episodes_ == 0.0) throw std::invalid_argument("eNAC critic has no episodes to solve");
  const RegularisedSolution solution = RegularisedSolve(A_, b_);
  return {solution.x.head(parameter_count_),
          solution.x.tail(A_.rows() - parameter_count_),
          {.samples = static_cast<Eigen::Index>(std::lround(episodes_)),
           .condition_number = solution.condition_number,
           .regularisation = solution.regularisation}};
}

EpisodicNacSolution EstimateEpisodicNac(const std::vector<Episode>& episodes,
                                        const GaussianLinearPolicy& policy, double gamma,
                                        EnacBaseline baseline) {
  return EstimateEpisodicNac(ScoreEpisodes(episodes, policy, gamma), gamma, baseline);
}

EpisodicNacSolution EstimateEpisodicNac(const std::vector<EpisodeScores>& scored, double gamma,
                                        EnacBaseline baseline) {
  RequireScoredEpisodes(scored);
  EpisodicNacCritic critic(scored.front().scores.rows(), baseline);
  for (const EpisodeScores& s : scored) critic.Add(s, gamma);
  return critic.Solve();
}

}  // namespace natgrad
