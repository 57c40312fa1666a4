// Exact ground truth of a policy (any MdpPolicy) on a finite MDP (docs/derivations.md, "Finite
// MDPs"), by one sparse solver of M = I − γP_π + e_r e_rᵀ and its transpose (UMFPACK's LU by
// default, or any SparseSystemFactory: PETSc's Krylov solves with algebraic multigrid in
// natgrad::petsc), never densely. M, pinned at a recurrent state r, stays well conditioned as
// γ → 1 where I − γP_π does not, and gives V as V(r)·1 plus an O(1) relative value h, so that
// the advantages in ∇J are not differences of numbers of size 1/(1 − γ):
//
//   P_π = Σ_a diag(π(a|·)) P_a,  c_π(s) = Σ_a π(a|s) c(s, a),
//   V = (I − γP_π)⁻¹ c_π,  Q(s, a) = c(s, a) + γ (P_a V)(s),  J = p₀ᵀV   (total discounted cost)
//   η = (I − γP_πᵀ)⁻¹ p₀ = Σ_t γ^t Pr(s_t = ·),  d^π = (1 − γ) η          (normalised)
//   ∇J = Σ_s η(s) Σ_a π(a|s) ∇log π(a|s) Q(s, a)                          (eq. 12)
//   F = Σ_s d^π(s) Σ_a π(a|s) ∇log π ∇log πᵀ (eq. 18),  natural gradient F⁻¹∇J,
//   compatible weights w = (1 − γ)F⁻¹∇J — the conventions of the LQ references.
// A terminal state (finite_mdp.h) is one of P_π's absorbing states, of V = 0; the sums over s
// leave it out, as the episode takes no action there (d^π keeps the time spent in it, so F's
// weights sum to the discounted share of the steps taken, 1 − E[γ^T]).
#ifndef NATGRAD_REFERENCE_FINITE_MDP_REFERENCE_H_
#define NATGRAD_REFERENCE_FINITE_MDP_REFERENCE_H_

#include <Eigen/Core>

#include "natgrad/math/sparse_system.h"
#include "natgrad/model/finite_mdp.h"

namespace natgrad::reference {

// The largest κ∞(M) accepted: the results' relative error is about κ∞(M)·2⁻⁵³ ≤ 1.1e-6 with
// UMFPACK's LU (with an iterative solver, κ∞(M) times its relative residual).
inline constexpr double kMaxCondition = 1e10;

class FiniteMdpReference {
 public:
  // @throws std::invalid_argument if the policy's state or action count differs, a sparse
  //   factorisation fails (M is always invertible for γ < 1, so this means bad input), or
  //   κ∞(M) > kMaxCondition (a chain of several recurrent classes, or mixing too slowly for γ:
  //   the message names γ and κ); what `solver` throws.
  FiniteMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy,
                     const SparseSystemFactory& solver = FactoriseByUmfpack);

  double J() const { return J_; }
  const Eigen::VectorXd& V() const { return V_; }
  const Eigen::MatrixXd& Q() const { return Q_; }                  // S×A
  const Eigen::VectorXd& StateDistribution() const { return d_; }  // normalised d^π
  const Eigen::VectorXd& Gradient() const { return gradient_; }    // ∇_θ J
  const Eigen::MatrixXd& Fisher() const { return fisher_; }        // F(θ), eq. 18
  // F⁻¹∇J. @throws std::invalid_argument if F is singular (features that do not vary across
  //   the actions of some visited state carry no information).
  Eigen::VectorXd NaturalGradient() const;
  Eigen::VectorXd CompatibleWeights() const { return (1.0 - gamma_) * NaturalGradient(); }
  // κ∞(M) = ‖M‖∞‖M⁻¹‖∞ (‖M⁻¹‖∞ = max M⁻¹1 exactly, as M⁻¹ ≥ 0 entrywise).
  double Condition() const { return condition_; }

 private:
  double gamma_, J_ = 0.0, condition_ = 0.0;
  Eigen::VectorXd V_, d_, gradient_;
  Eigen::MatrixXd Q_, fisher_;
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_FINITE_MDP_REFERENCE_H_
