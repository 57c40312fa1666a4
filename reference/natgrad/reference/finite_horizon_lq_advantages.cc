#include "natgrad/reference/finite_horizon_lq_advantages.h"

#include <stdexcept>
#include <string>

#include "natgrad/math/interruption.h"

namespace natgrad::reference {
namespace {

double TableBytes(const LinearQuadraticSystem& system, int horizon) {
  const double n = static_cast<double>(system.state_dim()),
               m = static_cast<double>(system.action_dim());
  return 8.0 * (horizon + 1.0) * (m * n + m * m + 1.0);
}

}  // namespace

bool FiniteHorizonLqAdvantages::Fits(const LinearQuadraticSystem& system, int horizon,
                                     double memory) {
  return TableBytes(system, horizon) <= memory;
}

FiniteHorizonLqAdvantages::FiniteHorizonLqAdvantages(const LinearQuadraticSystem& system,
                                                     const LqPolicyCoordinates& policy, int horizon,
                                                     double memory)
    : K_(policy.K()) {
  const ClosedLoop loop = policy.Loop(system);
  const Eigen::Index n = system.state_dim();
  if (horizon < 0) {
    throw std::invalid_argument("LQ advantages need N >= 0, got " + std::to_string(horizon));
  }
  const double bytes = TableBytes(system, horizon);
  if (bytes > memory) {
    throw std::invalid_argument("LQ advantages over N = " + std::to_string(horizon) + " need " +
                                std::to_string(bytes / (1024.0 * 1024.0)) + " MiB, more than " +
                                std::to_string(memory / (1024.0 * 1024.0)) + " MiB");
  }
  const auto steps = static_cast<std::size_t>(horizon) + 1;
  gain_terms_.resize(steps);
  exploration_terms_.resize(steps);
  mean_terms_.resize(steps);
  const double g = system.gamma();
  Eigen::MatrixXd P_next = Eigen::MatrixXd::Zero(n, n);
  for (int t = horizon; t >= 0; --t) {
    PollInterruption();
    const auto k = static_cast<std::size_t>(t);
    // ½·GainSensitivity and ExplorationSensitivity: the same derivatives of Q_t.
    gain_terms_[k] = 0.5 * GainSensitivity(system, K_, loop, P_next);
    exploration_terms_[k] = ExplorationSensitivity(system, P_next);
    mean_terms_[k] = exploration_terms_[k].cwiseProduct(loop.Sigma).sum();
    P_next = loop.CostToGo(P_next, g);
  }
}

double FiniteHorizonLqAdvantages::operator()(int t, const Eigen::VectorXd& x,
                                             const Eigen::VectorXd& u) const {
  if (t < 0 || t > horizon() || x.size() != K_.cols() || u.size() != K_.rows()) {
    throw std::invalid_argument("LQ advantage: needs t in [0, " + std::to_string(horizon()) +
                                "], x of " + std::to_string(K_.cols()) + " and u of " +
                                std::to_string(K_.rows()) +
                                " entries, got t = " + std::to_string(t) + ", " +
                                std::to_string(x.size()) + " and " + std::to_string(u.size()));
  }
  const auto k = static_cast<std::size_t>(t);
  const Eigen::VectorXd e = u - K_ * x;
  return 2.0 * e.dot(gain_terms_[k] * x) + e.dot(exploration_terms_[k] * e) - mean_terms_[k];
}

}  // namespace natgrad::reference
