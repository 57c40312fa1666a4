#include "natgrad/estimators/likelihood_ratio.h"

#include <cmath>

#include "natgrad/estimators/score_sums.h"

namespace natgrad {
namespace {

// (1/M) Σ_e ψ_e ⊙ (r_e − b) with b = 0 or b_k = Σ ψ_k² r / Σ ψ_k² (0 where Σ ψ_k² = 0).
// Columns of `psi` are the episodes' ψ_e, `r` their returns.
Eigen::VectorXd BaselinedAverage(const Eigen::MatrixXd& psi, const Eigen::VectorXd& r,
                                 Baseline baseline) {
  const Eigen::Index M = psi.cols();
  Eigen::VectorXd b = Eigen::VectorXd::Zero(psi.rows());
  if (baseline == Baseline::kOptimal) {
    const Eigen::MatrixXd psi2 = psi.cwiseAbs2();
    const Eigen::VectorXd denominator = psi2.rowwise().sum();
    b = (psi2 * r).cwiseQuotient(denominator).unaryExpr(
        [](double v) { return std::isfinite(v) ? v : 0.0; });
  }
  // Σ_e ψ_{e,k}(r_e − b_k) = (ψ r)_k − b_k Σ_e ψ_{e,k}.
  return (psi * r - b.cwiseProduct(psi.rowwise().sum())) / static_cast<double>(M);
}

}  // namespace

GradientEstimate EstimateReinforce(const std::vector<Episode>& episodes,
                                   const GaussianLinearPolicy& policy, double gamma,
                                   Baseline baseline) {
  const std::vector<EpisodeScores> scored = ScoreEpisodes(episodes, policy, gamma);
  const Eigen::Index M = static_cast<Eigen::Index>(scored.size());
  Eigen::MatrixXd psi(policy.ParameterCount(), M);
  Eigen::VectorXd returns(M);
  for (Eigen::Index e = 0; e < M; ++e) {
    psi.col(e) = scored[e].scores.rowwise().sum();
    returns(e) = scored[e].discounted_costs.sum();
  }
  return {BaselinedAverage(psi, returns, baseline), {.samples = M}};
}

GradientEstimate EstimateGpomdp(const std::vector<Episode>& episodes,
                                const GaussianLinearPolicy& policy, double gamma,
                                Baseline baseline) {
  const std::vector<EpisodeScores> scored = ScoreEpisodes(episodes, policy, gamma);
  const Eigen::Index M = static_cast<Eigen::Index>(scored.size());
  const Eigen::Index steps = scored.front().discounted_costs.size();
  Eigen::MatrixXd running = Eigen::MatrixXd::Zero(policy.ParameterCount(), M);  // ψ_{e,t}
  Eigen::VectorXd costs(M);
  Eigen::VectorXd gradient = Eigen::VectorXd::Zero(policy.ParameterCount());
  for (Eigen::Index t = 0; t < steps; ++t) {
    for (Eigen::Index e = 0; e < M; ++e) {
      running.col(e) += scored[e].scores.col(t);
      costs(e) = scored[e].discounted_costs(t);
    }
    gradient += BaselinedAverage(running, costs, baseline);
  }
  return {gradient, {.samples = M}};
}

}  // namespace natgrad
