// Closed-form ground truth of a Gaussian linear policy on an LQ system over a finite horizon
// (the episodic case: eNAC, REINFORCE, GPOMDP), any γ ∈ (0, 1] and any gain K, in natgrad's
// parameterisation or any other (LqPolicyCoordinates; docs/derivations.md). O(N·n³) time on
// construction, and memory for all N + 1 moments up to 64 MiB (by default), O(√N·n²) beyond
// (checkpoints of the forward pass), with X_t = E[x_t x_tᵀ] and cost-to-go P_t:
//
//   X_0 = Σ_0 + μ_0μ_0ᵀ,  X_{t+1} = A_K X_t A_Kᵀ + W;   P_{N+1} = 0,  P_t = Q + KᵀRK +
//   γA_KᵀP_{t+1}A_K J_N(θ) = E[Σ_{t=0}^{N} γ^t c_t] = Σ_t γ^t (tr((Q + KᵀRK)X_t) + tr(RΣ_σ)) ∇_K
//   J_N = Σ_t γ^t 2(RK + γBᵀP_{t+1}A_K) X_t,  ∂J_N/∂σ_i² = Σ_t γ^t (R + γBᵀP_{t+1}B)_ii F_N(θ) =
//   Σ_{t=0}^{N} E[F(θ, x_t)]   (summed, undiscounted: blocks Σ_t X_t/σ_i²,
//            (N+1)·2(σ_i'/σ_i)²; it is the Fisher information of the trajectory, section 3.1).
#ifndef NATGRAD_REFERENCE_FINITE_HORIZON_LQ_REFERENCE_H_
#define NATGRAD_REFERENCE_FINITE_HORIZON_LQ_REFERENCE_H_

#include <Eigen/Core>

#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/reference/lq_quantities.h"

namespace natgrad::reference {

class FiniteHorizonLqReference {
 public:
  // The horizon N counts the last time step: costs c_0 … c_N are summed (N + 1 actions).
  // The moments X_0 … X_N are all kept if they fit in `moment_memory` bytes, else
  // recomputed from checkpoints (same results, bit for bit).
  // N ≤ kMostHorizon = 10⁷ (the CLI's bound): past it the O(N·n³) sweep runs for minutes
  // without end in sight and the checkpoints' recomputation doubles it.
  // @throws std::invalid_argument if N is outside [0, 10⁷] or the dimensions of policy and
  //   system differ.
  FiniteHorizonLqReference(const LinearQuadraticSystem& system, LqPolicyCoordinates policy,
                           int horizon, double moment_memory = kDefaultMomentMemory);
  static constexpr double kDefaultMomentMemory = 64.0 * 1024 * 1024;
  static constexpr int kMostHorizon = 10'000'000;

  int horizon() const { return horizon_; }
  // J_N(θ) = E[Σ_{t=0}^{N} γ^t c_t].
  double J() const { return J_; }
  // ∇_θ J_N(θ) (θ = [vec K; η] for natgrad's policy).
  const Eigen::VectorXd& Gradient() const { return gradient_; }
  // F_N(θ) = Σ_{t=0}^{N} E[F(θ, x_t)] = E[∇log p(τ) ∇log p(τ)ᵀ] of the trajectory τ.
  const Eigen::MatrixXd& Fisher() const { return fisher_; }
  // F_N⁻¹∇J_N. @throws std::invalid_argument if F_N is singular.
  Eigen::VectorXd NaturalGradient() const;
  // The limit of Table 2's eNAC w as episodes → ∞ (docs/estimators.md): with
  // ψ = Σ_t γ^t∇log π_t, E[ψψᵀ] = Σ_t γ^{2t}E[F(θ, x_t)] and E[ψ·Σ_t γ^t c_t] =
  // Σ_t γ^{2t}·∂_t J, ∂_t J the gradient of E[Σ_{τ≥t} γ^{τ−t}c_τ] through step t's action;
  // so w → (Σ_t γ^{2t}F_t)⁻¹ Σ_t γ^{2t}∂_t J. Equal to NaturalGradient() when γ = 1.
  // @throws std::invalid_argument if that weighted Fisher matrix is singular.
  Eigen::VectorXd EpisodicNacLimit() const;
  // The two expectations eNAC's statistics estimate (steps 4.1–4.2): E[ψψᵀ] = Σ_t γ^{2t}F_t
  // and E[ψ·Σ_t γ^t c_t] = Σ_t γ^{2t}∂_t J (with E[ψ] = 0 and E[R] = J_N for the constant).
  Eigen::MatrixXd EpisodicNacFisher() const;
  const Eigen::VectorXd& EpisodicNacGradient() const { return episodic_gradient_; }
  // Cost-to-go at t = 0: J_N = tr(P_0 X_0) + c_0 (an independent route to J_N).
  const Eigen::MatrixXd& P0() const { return P0_; }
  double value_constant0() const { return c0_; }
  // Σ_{t=0}^{N} E[x_t x_tᵀ].
  const Eigen::MatrixXd& SummedStateMoment() const { return summed_moment_; }

 private:
  LqPolicyCoordinates policy_;
  int horizon_;
  double J_ = 0.0, c0_ = 0.0;
  Eigen::VectorXd gradient_;
  Eigen::MatrixXd fisher_, P0_, summed_moment_;
  Eigen::VectorXd episodic_gradient_;  // Σ_t γ^{2t}∂_t J
  Eigen::MatrixXd episodic_moment_;    // Σ_t γ^{2t}X_t
  double episodic_weight_ = 0.0;       // Σ_t γ^{2t}
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_FINITE_HORIZON_LQ_REFERENCE_H_
