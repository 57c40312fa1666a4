// Exact ground truth of a policy (any MdpPolicy) on a finite MDP under the average-cost criterion,
// the criterion of the paper's footnote 2 (Baxter & Bartlett 2001; docs/derivations.md, "Average
// cost"), by sparse LU (UMFPACK), never densely. With P_π and c_π as in finite_mdp_reference.h
// and a policy whose chain has one recurrent class:
//
//   stationary distribution  dᵀP_π = dᵀ, dᵀ1 = 1;      average cost  η = dᵀc_π
//   differential value       (I − P_π)h = c_π − η1, dᵀh = 0;  Q(s, a) = c(s, a) − η + (P_a h)(s)
//   gradient                 ∇η = Σ_s d(s) Σ_a π(a|s) ∇log π(a|s) Q(s, a)
//   Fisher                   F = Σ_s d(s) Σ_a π(a|s) ∇log π ∇log πᵀ, natural gradient F⁻¹∇η
//
// One factorisation serves d and h: M = I − P_π + 1e₀ᵀ is non-singular exactly when P_π is
// unichain, Mᵀd = e₀ (since dᵀ(I − P_π) = 0), and g = M⁻¹c_π solves the Poisson equation with
// g(0) = η, so h = g − (dᵀg)1.
//
// GPOMDP with eligibility discount β (z_t = βz_{t−1} + ∇log π(a_t|s_t), the average of c_t z_t
// over one long stream) does not estimate ∇η but its biased target
//
//   ∇_βη = Σ_s d(s) Σ_a π(a|s) ∇log π(a|s) Q_β(s, a),  Q_β = c + β P_a V_β,  V_β = (I − βP_π)⁻¹c_π,
//
// Baxter & Bartlett's π_θᵀ(∇P)J_β when c(s, a) is the expected reward of the next state, and
// ∇_βη → ∇η as β → 1.
#ifndef NATGRAD_REFERENCE_AVERAGE_COST_MDP_REFERENCE_H_
#define NATGRAD_REFERENCE_AVERAGE_COST_MDP_REFERENCE_H_

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {

class AverageCostMdpReference {
 public:
  // It keeps the scores ∇log π(a|s) of the states d visits, d·S·A numbers, for the gradients
  // of any Q. The MDP's γ is not used. @throws std::invalid_argument if the policy does not fit
  //   the MDP, it has a terminal state, or P_π has more than one recurrent class (no unique η: M
  //   is singular).
  AverageCostMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy);

  double eta() const { return eta_; }
  const Eigen::VectorXd& StationaryDistribution() const { return d_; }
  const Eigen::VectorXd& DifferentialValue() const { return h_; }  // dᵀh = 0
  const Eigen::MatrixXd& Q() const { return Q_; }                  // S×A, differential
  const Eigen::VectorXd& Gradient() const { return gradient_; }    // ∇_θ η
  const Eigen::MatrixXd& Fisher() const { return fisher_; }
  // F⁻¹∇η. @throws std::invalid_argument if F is singular.
  Eigen::VectorXd NaturalGradient() const;

  // GPOMDP's limit ∇_βη for β ∈ [0, 1) (one more factorisation, of I − βP_π).
  // @throws std::invalid_argument unless β ∈ [0, 1).
  Eigen::VectorXd DiscountedTraceGradient(double beta) const;

 private:
  FiniteMdp mdp_;
  PolicyChain chain_;
  Eigen::MatrixXd scores_;  // d×(S·A), column s·A + a = ∇log π(a|s) where d(s) > 0, else 0
  double eta_ = 0.0;
  Eigen::VectorXd d_, h_, gradient_;
  Eigen::MatrixXd Q_, fisher_;

  // Σ_s d(s) Σ_a π(a|s) ∇log π(a|s) q(s, a).
  Eigen::VectorXd ScoreWeighted(const Eigen::MatrixXd& q) const;
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_AVERAGE_COST_MDP_REFERENCE_H_
