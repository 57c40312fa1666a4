#include "natgrad/verify/episode_controls.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "natgrad/estimators/likelihood_ratio.h"

namespace natgrad::verify {
namespace {

constexpr int kPilotBatchesPerControl = 10;

const char* ControlName(EpisodeControl block) {
  switch (block) {
    case EpisodeControl::kValue:
      return "the value control Σ_t γ^t c_t S_{≤t} − Σ_t γ^t A_t ∇log π_t, A_t the exact "
             "advantage (mean 0)";
    case EpisodeControl::kPastCosts:
      return "the costs before each score, Σ_t ∇log π_t Σ_{k<t} γ^k c_k (mean 0)";
    case EpisodeControl::kScoreSums: return "the score sums Σ_t ∇log π_t (mean 0)";
    case EpisodeControl::kGpomdpBaseline: return "natgrad's GPOMDP's baseline term (mean 0)";
    case EpisodeControl::kReinforceBaseline: return "natgrad's REINFORCE's baseline term (mean 0)";
    case EpisodeControl::kCrossReturns:
      return "score sums times the other episodes' returns (mean 0)";
    case EpisodeControl::kCrossCosts:
      return "partial score sums times the other episodes' costs (mean 0)";
    case EpisodeControl::kGpomdp: return "natgrad's GPOMDP (mean ∇J_N)";
  }
  throw std::logic_error("unknown episode control");
}

// Per batch: the episodes' statistics that the blocks are made of, summed over the batch.
struct BatchSums {
  Eigen::VectorXd gpomdp, reinforce, advantage, scores;  // Σ_t g_t S_{≤t}, R·S, Σ_t a_t s_t, S
  Eigen::VectorXd cross_returns, cross_costs;  // Σ_{i≠j} S_i R_j, Σ_{i≠j} Σ_t S_{i,≤t}g_{j,t}
};

BatchSums Sum(const EpisodeBatch& batch, const Problem::Advantages& advantages, Eigen::Index d) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d);
  BatchSums sums{zero, zero, zero, zero, zero, zero};
  Eigen::Index longest = 0;
  for (const EpisodeScores& e : batch.scored) longest = std::max(longest, e.scores.cols());
  // Σ_i S_{i,≤t} (an episode past its end keeps its whole S) and Σ_j g_{j,t}.
  Eigen::MatrixXd partial_scores = Eigen::MatrixXd::Zero(d, longest);
  Eigen::VectorXd costs_at = Eigen::VectorXd::Zero(longest);
  double returns = 0.0;
  for (std::size_t e = 0; e < batch.scored.size(); ++e) {
    const EpisodeScores& episode = batch.scored[e];
    const Eigen::Index T = episode.scores.cols();
    if (episode.discounted_costs.size() != T) {
      throw std::invalid_argument("control variates: episode " + std::to_string(e) + " has " +
                                  std::to_string(T) + " score columns and " +
                                  std::to_string(episode.discounted_costs.size()) + " costs");
    }
    Eigen::VectorXd cumulative = zero, gpomdp = zero;
    for (Eigen::Index t = 0; t < T; ++t) {
      cumulative += episode.scores.col(t);
      gpomdp += episode.discounted_costs(t) * cumulative;
      partial_scores.col(t) += cumulative;
    }
    partial_scores.rightCols(longest - T).colwise() += cumulative;
    costs_at.head(T) += episode.discounted_costs;
    const double R = episode.discounted_costs.sum();
    returns += R;
    sums.gpomdp += gpomdp;
    sums.reinforce += R * cumulative;
    sums.scores += cumulative;
    if (advantages) {
      const Eigen::VectorXd a = advantages(batch.episodes[e]);
      sums.advantage += episode.scores * a;
    }
  }
  sums.cross_returns = sums.scores * returns - sums.reinforce;
  sums.cross_costs = partial_scores * costs_at - sums.gpomdp;
  return sums;
}

}  // namespace

std::vector<EpisodeControl> OfferedControls(const Problem& problem) {
  if (!problem.natgrads_sampler()) return {};
  if (!problem.advantages()) return {EpisodeControl::kGpomdp, EpisodeControl::kScoreSums};
  return {EpisodeControl::kValue,
          EpisodeControl::kPastCosts,
          EpisodeControl::kScoreSums,
          EpisodeControl::kGpomdpBaseline,
          EpisodeControl::kReinforceBaseline,
          EpisodeControl::kCrossReturns,
          EpisodeControl::kCrossCosts};
}

long long PilotForControls(const Problem& problem, const std::vector<EpisodeControl>& offered) {
  const auto d = static_cast<long long>(problem.labels().size());
  return kPilotBatchesPerControl * (d * static_cast<long long>(offered.size()) + 1);
}

EpisodeControlSet FitControls(const Problem& problem, const std::vector<EpisodeControl>& offered,
                              long long pilot_batches) {
  const ProblemTargets& t = problem.targets();
  const Eigen::Index d = t.gradient.size();
  EpisodeControlSet set;
  for (EpisodeControl block : offered) {
    set.blocks.push_back(block);
    if (pilot_batches < PilotForControls(problem, set.blocks)) {
      set.blocks.pop_back();
      break;
    }
    set.variates.names.emplace_back(ControlName(block));
  }
  set.variates.means = Eigen::VectorXd::Zero(d * static_cast<Eigen::Index>(set.blocks.size()));
  for (std::size_t k = 0; k < set.blocks.size(); ++k) {
    if (set.blocks[k] == EpisodeControl::kGpomdp) {
      set.variates.means.segment(static_cast<Eigen::Index>(k) * d, d) =
          t.gradient + t.truncation_bias;
    }
  }
  return set;
}

Eigen::VectorXd ControlValues(const EpisodeBatch& batch, const Problem& problem,
                              const std::vector<EpisodeControl>& blocks) {
  const auto d = static_cast<Eigen::Index>(problem.labels().size());
  const auto M = static_cast<double>(batch.scored.size());
  const BatchSums sums = Sum(batch, problem.advantages(), d);
  const double pairs = M * (M - 1.0);
  // The blocks of pairs of episodes are exactly 0 at M = 1 (their round-off, which B could
  // scale up, is not drawn).
  const bool paired = M >= 2;
  Eigen::VectorXd h = Eigen::VectorXd::Zero(d * static_cast<Eigen::Index>(blocks.size()));
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    auto block = h.segment(static_cast<Eigen::Index>(k) * d, d);
    switch (blocks[k]) {
      case EpisodeControl::kValue: block = (sums.gpomdp - sums.advantage) / M; break;
      case EpisodeControl::kPastCosts: block = (sums.reinforce - sums.gpomdp) / M; break;
      case EpisodeControl::kScoreSums: block = sums.scores / M; break;
      case EpisodeControl::kGpomdpBaseline:
        if (paired)
          block = sums.gpomdp / M - EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
        break;
      case EpisodeControl::kReinforceBaseline:
        if (paired) {
          block = sums.reinforce / M - EstimateReinforce(batch.scored, Baseline::kOptimal).gradient;
        }
        break;
      case EpisodeControl::kCrossReturns:
        if (paired) block = sums.cross_returns / pairs;
        break;
      case EpisodeControl::kCrossCosts:
        if (paired) block = sums.cross_costs / pairs;
        break;
      case EpisodeControl::kGpomdp:
        block =
            EstimateGpomdp(batch.scored, paired ? Baseline::kOptimal : Baseline::kNone).gradient;
        break;
    }
  }
  return h;
}

}  // namespace natgrad::verify
