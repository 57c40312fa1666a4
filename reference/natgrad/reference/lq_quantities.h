// Building blocks shared by the infinite- and finite-horizon LQ references
// (docs/derivations.md). With u = Kx + σ∘ε the closed loop is x' = A_K x + noise with
//
//   A_K = A + BK,   W = B diag(σ²) Bᵀ + Σ_T,   E[c | x] = xᵀ(Q + KᵀRK)x + tr(R diag(σ²)).
#ifndef NATGRAD_REFERENCE_LQ_QUANTITIES_H_
#define NATGRAD_REFERENCE_LQ_QUANTITIES_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad::reference {

// A gain K and exploration σ in the system's terms. @throws std::invalid_argument if K is not
// m×n for the system's n states and m actions, or σ does not have m entries.
struct ClosedLoop {
  ClosedLoop(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
             const Eigen::VectorXd& sigma);
  ClosedLoop(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy)
      : ClosedLoop(system, policy.K(), policy.Sigma()) {}

  Eigen::MatrixXd A_K;             // A + BK
  Eigen::MatrixXd stage_cost;      // Q + KᵀRK
  Eigen::MatrixXd W;               // B diag(σ²) Bᵀ + Σ_T
  Eigen::MatrixXd initial_moment;  // E[x_0 x_0ᵀ] = Σ_0 + μ_0μ_0ᵀ
  Eigen::VectorXd sigma;           // σ(η)
  double exploration_cost;         // tr(R diag(σ²))
};

// ∂/∂K of E[c(x,u) + γ x'ᵀP'x' | x] = 2(RK + γBᵀP'A_K) x xᵀ: the factor 2(RK + γBᵀP'A_K).
Eigen::MatrixXd GainSensitivity(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
                                const ClosedLoop& loop, const Eigen::MatrixXd& P_next);
// ∂/∂σ_i² of the same expectation: diag(R + γBᵀP'B).
Eigen::VectorXd ExplorationSensitivity(const LinearQuadraticSystem& system,
                                       const Eigen::MatrixXd& P_next);

// Chain rule to θ = [vec K; η]: ∂J/∂K_ij as given, ∂J/∂η_i = ∂J/∂σ_i² · 2σ_iσ_i'.
Eigen::VectorXd ThetaGradient(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& dJ_dK,
                              const Eigen::VectorXd& dJ_dsigma2);

// Solves F d = g for the block-diagonal F = policy.StateMomentFisher(M, count) (M symmetric
// positive semi-definite): rows of K by an LDLT of M, η in closed form.
// @throws std::invalid_argument if M is singular on g's K-part or σ_i' underflows to 0 (the
//   Fisher matrix is then singular; the message names the block and η_i).
Eigen::VectorXd SolveFisher(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& M,
                            double count, const Eigen::VectorXd& g);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_LQ_QUANTITIES_H_
