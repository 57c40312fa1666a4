#include "natgrad/rollout/episode.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

double Episode::DiscountedCost(double gamma) const {
  double total = 0.0, discount = 1.0;
  for (double c : costs) {
    total += discount * c;
    discount *= gamma;
  }
  return total;
}

EpisodeSampler::EpisodeSampler(const LinearQuadraticSystem& system, AnyGaussianLinearPolicy policy)
    : system_(system),
      policy_(std::move(policy)),
      start_(system.mu0(), system.Sigma0()),
      transition_noise_(Eigen::VectorXd::Zero(system.state_dim()), system.SigmaT()) {
  const bool fits = std::visit(
      [&](const auto& p) {
        return p.state_dim() == system.state_dim() && p.action_dim() == system.action_dim();
      },
      policy_);
  if (!fits) throw std::invalid_argument("policy and system dimensions differ");
}

Episode EpisodeSampler::Sample(int horizon, RandomEngine& engine) const {
  return SampleFrom(start_.Draw(engine), horizon, engine);
}

Episode EpisodeSampler::SampleFrom(const Eigen::VectorXd& x0, int horizon,
                                   RandomEngine& engine) const {
  if (horizon < 0) {
    throw std::invalid_argument("horizon N must be >= 0, got " + std::to_string(horizon));
  }
  RequireLength("start state x0", x0.size(), system_.state_dim());
  Episode episode;
  episode.states.reserve(horizon + 2);
  episode.actions.reserve(horizon + 1);
  episode.costs.reserve(horizon + 1);
  episode.states.push_back(x0);
  for (int t = 0; t <= horizon; ++t) {
    const Eigen::VectorXd& x = episode.states.back();
    const Eigen::VectorXd epsilon = StandardNormalVector(system_.action_dim(), engine);
    Eigen::VectorXd u = std::visit([&](const auto& p) { return p.Action(x, epsilon); }, policy_);
    episode.costs.push_back(system_.Cost(x, u));
    Eigen::VectorXd next = system_.A() * x + system_.B() * u + transition_noise_.Draw(engine);
    episode.actions.push_back(std::move(u));
    episode.states.push_back(std::move(next));
  }
  return episode;
}

}  // namespace natgrad
