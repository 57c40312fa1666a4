// A differentiable stochastic policy on a finite MDP, π_θ(a|s), in any parameterisation
// θ ∈ R^d: what the finite-MDP references (eq. 12, eq. 18), the sampler and the verdicts ask of
// it — the action probabilities π(·|s) of a state and the scores ∇_θ log π(a|s) of its actions.
// natgrad's GibbsPolicy is one; TabularMdpPolicy holds a user's probabilities and their
// Jacobian at one θ; a user's own class (a neural policy evaluated state by state) may be
// another. Implementations are immutable and safe to call from several threads.
#ifndef NATGRAD_MODEL_MDP_POLICY_H_
#define NATGRAD_MODEL_MDP_POLICY_H_

#include <memory>
#include <vector>

#include <Eigen/Core>

namespace natgrad {

class FiniteMdp;

class MdpPolicy {
 public:
  virtual ~MdpPolicy() = default;

  virtual Eigen::Index state_count() const = 0;
  virtual Eigen::Index action_count() const = 0;
  virtual Eigen::Index ParameterCount() const = 0;
  // π(·|s): A entries ≥ 0 that sum to 1.
  virtual Eigen::VectorXd Probabilities(Eigen::Index state) const = 0;
  // d×A, column a = ∇_θ log π(a|s); any finite column where π(a|s) = 0 (such an action is
  // never drawn and weighs 0 in every expectation).
  virtual Eigen::MatrixXd Scores(Eigen::Index state) const = 0;
  // Column `action` of Scores(state).
  virtual Eigen::VectorXd Score(Eigen::Index state, Eigen::Index action) const;

 protected:
  MdpPolicy() = default;
  MdpPolicy(const MdpPolicy&) = default;
  MdpPolicy(MdpPolicy&&) = default;
  MdpPolicy& operator=(const MdpPolicy&) = default;
  MdpPolicy& operator=(MdpPolicy&&) = default;
};

// @throws std::invalid_argument naming both counts unless the policy has the MDP's states and
//   actions.
void RequirePolicyFits(const FiniteMdp& mdp, const MdpPolicy& policy);

// |Σ_a π(a|s) − 1| allowed.
inline constexpr double kProbabilitySumTolerance = 1e-10;
// The rule of every π(·|s), a table's rows and a user's class alike: @throws
//   std::invalid_argument naming the state unless `pi` is `actions` finite numbers ≥ 0 that sum
//   to 1 (to kProbabilitySumTolerance).
void RequireDistribution(const Eigen::VectorXd& pi, Eigen::Index actions, Eigen::Index state);

// The same policy with only the parameters `free` (indices into θ, in the order given) left to
// vary, the rest frozen: the rows of its scores at those indices. @throws std::invalid_argument
// if the policy is null, `free` is empty, or an index is outside [0, d) or repeated.
std::shared_ptr<const MdpPolicy> Restricted(std::shared_ptr<const MdpPolicy> policy,
                                            std::vector<Eigen::Index> free);

}  // namespace natgrad

#endif  // NATGRAD_MODEL_MDP_POLICY_H_
