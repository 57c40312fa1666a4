#include "natgrad/reference/episodic_mdp_reference.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/math/fisher_solve.h"
#include "natgrad/math/interruption.h"
#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {

EpisodicMdpReference::EpisodicMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy,
                                           int horizon) {
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();
  if (horizon < 0) {
    throw std::invalid_argument("an episodic MDP reference needs N >= 0, got " +
                                std::to_string(horizon));
  }
  if ((horizon + 1.0) * static_cast<double>(S) * static_cast<double>(A) > kMostEntries) {
    throw std::invalid_argument(
        "an episodic MDP reference holds (N + 1)·S·A = " + std::to_string(horizon + 1) + "·" +
        std::to_string(S) + "·" + std::to_string(A) + " numbers, more than its 2^30 (8 GiB)");
  }
  const double gamma = mdp.gamma();
  const PolicyChain chain = MakePolicyChain(mdp, policy);
  const Eigen::MatrixXd& pi = chain.pi;
  const Eigen::MatrixXd P_pi(chain.P);

  // Q_k for k = 0 … N (k + 1 steps to go).
  std::vector<Eigen::MatrixXd> Q(horizon + 1);
  Q[0] = mdp.costs();
  for (int j = 1; j <= horizon; ++j) {
    PollInterruption();
    const Eigen::VectorXd V = pi.cwiseProduct(Q[j - 1]).rowwise().sum();
    Q[j] = mdp.costs();
    for (Eigen::Index a = 0; a < A; ++a) Q[j].col(a) += gamma * (mdp.P(a) * V);
  }
  J_ = mdp.start().dot(pi.cwiseProduct(Q[horizon]).rowwise().sum());

  gradient_ = episodic_gradient_ = Eigen::VectorXd::Zero(k);
  fisher_ = episodic_fisher_ = Eigen::MatrixXd::Zero(k, k);
  Eigen::VectorXd p = mdp.start();
  double discount = 1.0;
  for (int t = 0; t <= horizon; ++t, discount *= gamma) {
    PollInterruption();
    Eigen::VectorXd g = Eigen::VectorXd::Zero(k);
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(k, k);
    for (Eigen::Index s = 0; s < S; ++s) {
      if (p(s) == 0.0 || mdp.terminal(s)) continue;  // no action is taken at a terminal state
      const Eigen::MatrixXd scores = policy.Scores(s);
      const Eigen::VectorXd weights = pi.row(s).transpose();
      g += p(s) * scores * weights.cwiseProduct(Q[horizon - t].row(s).transpose());
      F += p(s) * scores * weights.asDiagonal() * scores.transpose();
    }
    gradient_ += discount * g;
    episodic_gradient_ += discount * discount * g;
    fisher_ += F;
    episodic_fisher_ += discount * discount * F;
    p = P_pi.transpose() * p;
  }
  // Q_{N−t} becomes A_t in place: no second (N + 1)·S·A table.
  advantages_ = std::move(Q);
  std::reverse(advantages_.begin(), advantages_.end());
  for (Eigen::MatrixXd& table : advantages_) {
    const Eigen::VectorXd V = pi.cwiseProduct(table).rowwise().sum();
    table.colwise() -= V;
  }
}

const Eigen::MatrixXd& EpisodicMdpReference::Advantages(int t) const {
  if (t < 0 || t >= static_cast<int>(advantages_.size())) {
    throw std::invalid_argument("episodic MDP advantages: t must be in [0, " +
                                std::to_string(advantages_.size() - 1) + "], got " +
                                std::to_string(t));
  }
  return advantages_[static_cast<std::size_t>(t)];
}

Eigen::VectorXd EpisodicMdpReference::NaturalGradient() const {
  return SolveFisherSystem(fisher_, gradient_, "episodic MDP");
}

Eigen::VectorXd EpisodicMdpReference::EpisodicNacLimit() const {
  return SolveFisherSystem(episodic_fisher_, episodic_gradient_, "episodic MDP (weighted)");
}

}  // namespace natgrad::reference
