// A policy on a finite MDP given by its numbers at one θ ∈ R^d, whatever computes them (a
// table, a neural network on state features, a user's own class): the probabilities π(a|s)
// (S×A) and their Jacobian ∂π(a|s)/∂θ, row s·A + a = ∇_θ π(a|s)ᵀ ((S·A)×d). The scores follow
// as ∇_θ log π(a|s) = ∇_θ π(a|s)/π(a|s). It holds S·A·(d + 1) numbers: for a policy too large
// for that, implement MdpPolicy to compute a state's scores on demand instead.
#ifndef NATGRAD_MODEL_TABULAR_MDP_POLICY_H_
#define NATGRAD_MODEL_TABULAR_MDP_POLICY_H_

#include <Eigen/Core>

#include "natgrad/model/mdp_policy.h"

namespace natgrad {

class TabularMdpPolicy final : public MdpPolicy {
 public:
  // @throws std::invalid_argument naming the entry and the rule it broke if: π is empty, or
  //   the Jacobian does not have S·A rows and ≥ 1 column; an entry is not finite; a
  //   row of π is not a distribution (RequireDistribution, mdp_policy.h); a state's
  //   Jacobian rows do not sum to 0 (to kSumTolerance times the sum of their magnitudes:
  //   Σ_a π(a|s) = 1 at every θ); or ∇_θ π(a|s) ≠ 0 where π(a|s) = 0 (a probability at its
  //   bound 0 is at a minimum, where a differentiable π has zero gradient; anything else
  //   would be an infinite score).
  TabularMdpPolicy(Eigen::MatrixXd probabilities, Eigen::MatrixXd jacobian);
  static constexpr double kSumTolerance = 1e-10;

  Eigen::Index state_count() const override { return probabilities_.rows(); }
  Eigen::Index action_count() const override { return probabilities_.cols(); }
  Eigen::Index ParameterCount() const override { return jacobian_.cols(); }
  Eigen::VectorXd Probabilities(Eigen::Index state) const override;
  // Column a = ∇π(a|s)/π(a|s), and 0 where π(a|s) = 0.
  Eigen::MatrixXd Scores(Eigen::Index state) const override;

  const Eigen::MatrixXd& probabilities() const { return probabilities_; }  // S×A
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }            // (S·A)×d

 private:
  Eigen::MatrixXd probabilities_, jacobian_;
};

// The numbers of any policy at its θ: π(a|s) and ∇π(a|s) = π(a|s)∇log π(a|s), state by state
// (to freeze a policy that is costly to evaluate, or to check one against another).
TabularMdpPolicy Tabulate(const MdpPolicy& policy);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_TABULAR_MDP_POLICY_H_
