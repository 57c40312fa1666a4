#include "natgrad/estimators/likelihood_ratio.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/estimators/score_sums.h"

namespace natgrad {
namespace {

// (1/M) Σ_e ψ_e ⊙ (r_e − b_e) with b_e = 0 or the leave-one-out optimal baseline
// b_{e,k} = Σ_{e'≠e} ψ_{e',k}² r_{e'} / Σ_{e'≠e} ψ_{e',k}² (0 where that sum is 0). Leaving
// episode e out makes b_e independent of it, so the estimate stays exactly unbiased.
// Columns of `psi` are the episodes' ψ_e, `r` their returns.
Eigen::VectorXd BaselinedAverage(const Eigen::MatrixXd& psi, const Eigen::VectorXd& r,
                                 Baseline baseline) {
  const Eigen::Index M = psi.cols();
  if (baseline == Baseline::kNone) return psi * r / static_cast<double>(M);
  if (M < 2) {
    throw std::invalid_argument("the leave-one-out optimal baseline needs >= 2 episodes, got " +
                                std::to_string(M));
  }
  const Eigen::MatrixXd psi2 = psi.cwiseAbs2();
  const Eigen::VectorXd numerator = psi2 * r, denominator = psi2.rowwise().sum();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(psi.rows());
  for (Eigen::Index e = 0; e < M; ++e) {
    const Eigen::VectorXd b = (numerator - r(e) * psi2.col(e))
                                  .cwiseQuotient(denominator - psi2.col(e))
                                  .unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
    sum += psi.col(e).cwiseProduct(Eigen::VectorXd::Constant(psi.rows(), r(e)) - b);
  }
  return sum / static_cast<double>(M);
}

}  // namespace

GradientEstimate EstimateReinforce(const std::vector<EpisodeScores>& scored, Baseline baseline) {
  RequireScoredEpisodes(scored);
  const Eigen::Index M = static_cast<Eigen::Index>(scored.size());
  Eigen::MatrixXd psi(scored.front().scores.rows(), M);
  Eigen::VectorXd returns(M);
  for (Eigen::Index e = 0; e < M; ++e) {
    psi.col(e) = scored[e].scores.rowwise().sum();
    returns(e) = scored[e].discounted_costs.sum();
  }
  return {BaselinedAverage(psi, returns, baseline), {.samples = M}};
}

GradientEstimate EstimateGpomdp(const std::vector<EpisodeScores>& scored, Baseline baseline) {
  RequireScoredEpisodes(scored);
  const Eigen::Index M = static_cast<Eigen::Index>(scored.size());
  const Eigen::Index p = scored.front().scores.rows();
  Eigen::Index steps = 0;
  for (const EpisodeScores& e : scored) steps = std::max(steps, e.scores.cols());
  Eigen::MatrixXd running = Eigen::MatrixXd::Zero(p, M);  // ψ_{e,t}
  Eigen::VectorXd costs(M);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(p);
  for (Eigen::Index t = 0; t < steps; ++t) {
    for (Eigen::Index e = 0; e < M; ++e) {
      // Past its end an episode keeps ψ_{e,T−1} at cost 0, so the baseline term −ψ_{e,t}b_t
      // stays: dropped, it would leave E[ψ_t 1{t < T}]b_t ≠ 0 (ending depends on the actions).
      const bool alive = t < scored[e].scores.cols();
      if (alive) running.col(e) += scored[e].scores.col(t);
      costs(e) = alive ? scored[e].discounted_costs(t) : 0.0;
    }
    gradient += BaselinedAverage(running, costs, baseline);
  }
  return {gradient, {.samples = M}};
}

GradientEstimate EstimateReinforce(const std::vector<Episode>& episodes,
                                   const GaussianLinearPolicy& policy, double gamma,
                                   Baseline baseline) {
  return EstimateReinforce(ScoreEpisodes(episodes, policy, gamma), baseline);
}

GradientEstimate EstimateGpomdp(const std::vector<Episode>& episodes,
                                const GaussianLinearPolicy& policy, double gamma,
                                Baseline baseline) {
  return EstimateGpomdp(ScoreEpisodes(episodes, policy, gamma), baseline);
}

}  // namespace natgrad
