#include "natgrad/rollout/mdp_sampler.h"

#include <stdexcept>
#include <string>
#include <utility>

#include <boost/random/uniform_01.hpp>

namespace natgrad {
namespace {

// The index i at which the running sum of `weights` first exceeds u·total.
template <typename Weights>
Eigen::Index Categorical(const Weights& weights, double u) {
  double running = 0.0;
  Eigen::Index last = 0;
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    if (weights(i) <= 0.0) continue;
    running += weights(i);
    last = i;
    if (u < running) return i;
  }
  return last;  // u within round-off of the total
}

}  // namespace

MdpSampler::MdpSampler(const FiniteMdp& mdp, const MdpPolicy& policy) : mdp_(mdp), policy_(policy) {
  RequirePolicyFits(mdp, policy);
}

Eigen::Index MdpSampler::StartState(RandomEngine& engine) const {
  return Categorical(mdp_.start(), boost::random::uniform_01<double>()(engine));
}

MdpTransition MdpSampler::Step(Eigen::Index s, RandomEngine& engine) const {
  boost::random::uniform_01<double> uniform;
  const Eigen::Index a = Categorical(policy_.Probabilities(s), uniform(engine));
  const double u = uniform(engine);
  double running = 0.0;
  Eigen::Index next = s;
  for (FiniteMdp::Transitions::InnerIterator it(mdp_.P(a), s); it; ++it) {
    if (it.value() <= 0.0) continue;
    running += it.value();
    next = it.col();
    if (u < running) break;
  }
  return {s, a, mdp_.costs()(s, a), next};
}

namespace {

Eigen::VectorXd Index(Eigen::Index i) {
  return Eigen::VectorXd::Constant(1, static_cast<double>(i));
}

}  // namespace

EpisodeScores MdpSampler::SampleEpisode(int horizon, double gamma, RandomEngine& engine,
                                        Episode* path) const {
  if (horizon < 0) {
    throw std::invalid_argument("an MDP episode needs horizon N >= 0, got " +
                                std::to_string(horizon));
  }
  Eigen::MatrixXd scores(policy_.ParameterCount(), horizon + 1);
  Eigen::VectorXd discounted_costs(horizon + 1);
  Eigen::Index s = StartState(engine);
  int steps = 0;
  for (double discount = 1.0; steps <= horizon && !mdp_.terminal(s); ++steps, discount *= gamma) {
    const MdpTransition tr = Step(s, engine);
    scores.col(steps) = policy_.Score(tr.state, tr.action);
    discounted_costs(steps) = discount * tr.cost;
    if (path) {
      path->states.push_back(Index(tr.state));
      path->actions.push_back(Index(tr.action));
      path->costs.push_back(tr.cost);
    }
    s = tr.next_state;
  }
  if (path) path->states.push_back(Index(s));
  if (steps <= horizon) {  // ended at a terminal state
    scores.conservativeResize(Eigen::NoChange, steps);
    discounted_costs.conservativeResize(steps);
  }
  // Tabular e_{s_0} as start features would cost S entries an episode: none.
  return {.scores = std::move(scores),
          .discounted_costs = std::move(discounted_costs),
          .start_features = {}};
}

}  // namespace natgrad
