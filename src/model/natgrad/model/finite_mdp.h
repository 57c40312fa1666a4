// A finite MDP with sparse transitions (the discrete counterpart of the LQ system):
// states s < S, actions a < A, P(s'|s, a) as one sparse S×S row-stochastic matrix per action,
// costs c(s, a), start distribution p(s_0) and discount γ ∈ (0, 1). Immutable: validated once.
//
// Terminal states end an episode on arrival: s_T is observed, no action is taken there and no
// cost is paid, so an episode has T ≤ N + 1 costs. A terminal state must be absorbing at zero
// cost (P(τ|τ, a) = 1, c(τ, a) = 0 for every a), so the MDP means the same whether a sampler
// stops at τ or runs on: J and ∇J are those of the absorbing chain, while the trajectory's Fisher
// matrix counts only the steps taken (an action at τ would add its score's noise, not its
// information).
#ifndef NATGRAD_MODEL_FINITE_MDP_H_
#define NATGRAD_MODEL_FINITE_MDP_H_

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "natgrad/model/mdp_policy.h"

namespace natgrad {

class FiniteMdp {
 public:
  using Transitions = Eigen::SparseMatrix<double, Eigen::RowMajor>;

  // @throws std::invalid_argument naming the field and the rule when: there are no states or
  //   actions; a transition matrix is not S×S, has a negative or non-finite entry, or a row
  //   that does not sum to 1 (to 1e-10); costs are not S×A or not finite; the start
  //   distribution has the wrong size, a negative entry or does not sum to 1; γ ∉ (0, 1); a
  //   terminal state is out of [0, S), repeated, not absorbing or of non-zero cost.
  FiniteMdp(std::vector<Transitions> transitions, Eigen::MatrixXd costs, Eigen::VectorXd start,
            double gamma, std::vector<Eigen::Index> terminal = {});

  Eigen::Index state_count() const { return costs_.rows(); }
  Eigen::Index action_count() const { return costs_.cols(); }
  const Transitions& P(Eigen::Index action) const { return transitions_[action]; }
  const Eigen::MatrixXd& costs() const { return costs_; }
  const Eigen::VectorXd& start() const { return start_; }
  double gamma() const { return gamma_; }
  // The terminal states in increasing order, and whether s is one (O(1)).
  const std::vector<Eigen::Index>& terminal_states() const { return terminal_states_; }
  bool terminal(Eigen::Index s) const { return is_terminal_[static_cast<std::size_t>(s)]; }

 private:
  void RequireTerminalStates();  // and fills is_terminal_

  std::vector<Transitions> transitions_;
  Eigen::MatrixXd costs_;
  Eigen::VectorXd start_;
  double gamma_;
  std::vector<Eigen::Index> terminal_states_;
  std::vector<bool> is_terminal_;  // S entries
};

// The Gibbs (softmax) policy π(a|s) ∝ exp(θᵀφ(s, a)) over state-action features; row
// s·A + a of `features` is φ(s, a)ᵀ. Score: ∇log π(a|s) = φ(s, a) − Σ_b π(b|s) φ(s, b).
class GibbsPolicy final : public MdpPolicy {
 public:
  // @throws std::invalid_argument if S or A < 1, S·A overflows, features is not (S·A)×k for θ
  //   of size k ≥ 1, or an entry is not finite.
  GibbsPolicy(Eigen::Index states, Eigen::Index actions, Eigen::MatrixXd features,
              Eigen::VectorXd theta);

  const Eigen::VectorXd& theta() const { return theta_; }
  const Eigen::MatrixXd& features() const { return features_; }  // row s·A + a is φ(s, a)ᵀ
  Eigen::Index ParameterCount() const override { return theta_.size(); }
  Eigen::Index state_count() const override { return states_; }
  Eigen::Index action_count() const override { return actions_; }
  GibbsPolicy WithTheta(Eigen::VectorXd theta) const;

  // π(·|s), computed with the log-sum-exp shift (no overflow for any finite θ).
  Eigen::VectorXd Probabilities(Eigen::Index state) const override;
  // All of a state's scores at once, column a = ∇log π(a|s) (one softmax instead of A).
  Eigen::MatrixXd Scores(Eigen::Index state) const override;

 private:
  Eigen::Index states_, actions_;
  Eigen::MatrixXd features_;
  Eigen::VectorXd theta_;
};

}  // namespace natgrad

#endif  // NATGRAD_MODEL_FINITE_MDP_H_
