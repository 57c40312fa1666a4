// Closed-form ground truth of a policy (any MdpPolicy) on a finite MDP over a finite horizon: the
// episodic counterpart of FiniteMdpReference, for episodes of costs c_0 … c_N (the episodic
// estimators' target). Dense recursions, O(N·S²·A): for small MDPs (footnote 2's three
// states), not for gridworlds. With p_t = Pr(s_t = ·) (p_0 = p(s_0), p_{t+1} = P_πᵀp_t) and the
// cost-to-go Q_k of k + 1 remaining steps (Q_0 = c, Q_k = c + γP V_{k−1}, V_k = Σ_a π Q_k):
//
//   J_N = p_0ᵀV_N,   ∇J_N = Σ_t γ^t Σ_s p_t(s) Σ_a π(a|s)∇log π(a|s) Q_{N−t}(s, a)   (eq. 12)
//
// and eNAC's limit for γ < 1 (docs/estimators.md): w = (Σ_t γ^{2t}F_t)⁻¹ Σ_t γ^{2t}g_t, with
// F_t = Σ_s p_t(s) Σ_a π ∇log π∇log πᵀ and g_t the t-th term of ∇J_N without its γ^t.
// Terminal states (finite_mdp.h) stay in p_t as absorbing, where Q = 0, and are left out of the
// sums over s: the episode takes no action there.
#ifndef NATGRAD_REFERENCE_EPISODIC_MDP_REFERENCE_H_
#define NATGRAD_REFERENCE_EPISODIC_MDP_REFERENCE_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"

namespace natgrad::reference {

class EpisodicMdpReference {
 public:
  // It holds Q_0 … Q_N (then A_N … A_0), (N + 1)·S·A numbers, at most kMostEntries (8 GiB).
  // @throws std::invalid_argument if N < 0, (N + 1)·S·A > kMostEntries (naming the sizes) or
  //   the policy does not fit the MDP.
  EpisodicMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy, int horizon);
  static constexpr double kMostEntries = 1024.0 * 1024 * 1024;

  double J() const { return J_; }
  const Eigen::VectorXd& Gradient() const { return gradient_; }
  // F_N = Σ_{t=0}^{N} F_t = E[∇log p(τ)∇log p(τ)ᵀ] of the trajectory τ, and F_N⁻¹∇J_N.
  const Eigen::MatrixXd& Fisher() const { return fisher_; }
  // @throws std::invalid_argument if F_N is singular.
  Eigen::VectorXd NaturalGradient() const;
  // @throws std::invalid_argument if Σ_t γ^{2t}F_t is singular.
  Eigen::VectorXd EpisodicNacLimit() const;
  // eNAC's statistics' expectations: E[ψψᵀ] = Σ_t γ^{2t}F_t and E[ψR] = Σ_t γ^{2t}g_t.
  const Eigen::MatrixXd& EpisodicNacFisher() const { return episodic_fisher_; }
  const Eigen::VectorXd& EpisodicNacGradient() const { return episodic_gradient_; }
  // A_t(s, a) = Q_{N−t}(s, a) − V_{N−t}(s), the advantage at time t (an S × A table, t ∈ [0, N]):
  // Σ_a π(a|s)A_t(s, a) = 0, and ∇J_N = E[Σ_t γ^t ∇log π(a_t|s_t) A_t(s_t, a_t)] (eq. 12 less
  // its baseline V). @throws std::invalid_argument if t is outside [0, N].
  const Eigen::MatrixXd& Advantages(int t) const;

 private:
  std::vector<Eigen::MatrixXd> advantages_;  // A_0 … A_N, the tables Q_N … Q_0 were
  double J_ = 0.0;
  Eigen::VectorXd gradient_, episodic_gradient_;
  Eigen::MatrixXd fisher_, episodic_fisher_;
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_EPISODIC_MDP_REFERENCE_H_
