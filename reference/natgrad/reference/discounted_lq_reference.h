// Closed-form ground truth of a Gaussian linear policy on an LQ system, infinite horizon,
// discount γ < 1, in natgrad's parameterisation or any other (LqPolicyCoordinates;
// docs/derivations.md; below Σ_σ = diag(σ²) is the policy's covariance Σ). Computed once on
// construction, O(n³ + m·n²):
//
//   V(x) = xᵀPx + c,       P = Q + KᵀRK + γA_KᵀPA_K,  c = (tr(RΣ_σ) + γ tr(PW))/(1 − γ)
//   J(θ) = E[Σ_t γ^t c_t] = μ_0ᵀPμ_0 + tr(PΣ_0) + c                  (total, not normalised)
//   S    = Σ_t γ^t E[x_t x_tᵀ] = M_0 + γ/(1−γ) W + γA_K S A_Kᵀ        (unnormalised)
//   ∇_K J = 2(RK + γBᵀPA_K) S,  ∂J/∂σ_i² = (R + γBᵀPB)_ii/(1 − γ)
//   F(θ) = E_{d^π}[F(θ, x)] (eq. 18) with d^π normalised: blocks (1−γ)S/σ_i², 2(σ_i'/σ_i)²
//   natural gradient F⁻¹∇J (eq. 20), compatible weights w = (1−γ)F⁻¹∇J (F w = (1−γ)∇J).
#ifndef NATGRAD_REFERENCE_DISCOUNTED_LQ_REFERENCE_H_
#define NATGRAD_REFERENCE_DISCOUNTED_LQ_REFERENCE_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/reference/lq_quantities.h"

namespace natgrad::reference {

class DiscountedLqReference {
 public:
  // @throws std::invalid_argument if γ = 1 (the discounted cost is infinite: use
  //   FiniteHorizonLqReference), if J(θ) does not exist (√γ·ρ(A+BK) ≥ 1; the message gives
  //   ρ and the bound 1/√γ), or if the dimensions of policy and system differ.
  DiscountedLqReference(const LinearQuadraticSystem& system, LqPolicyCoordinates policy);

  // J(θ) = E[Σ_{t≥0} γ^t c_t]: total discounted cost from x_0 ~ N(μ_0, Σ_0).
  double J() const { return J_; }
  // ∇_θ J(θ) of that total cost (θ = [vec K; η] for natgrad's policy).
  const Eigen::VectorXd& Gradient() const { return gradient_; }
  // F(θ) of eq. 18 over the normalised d^π(x) = (1−γ)Σ_t γ^t Pr(x_t = x).
  const Eigen::MatrixXd& Fisher() const { return fisher_; }
  // F⁻¹∇J (eq. 20, with G = F of section 3.1). @throws std::invalid_argument if F is singular.
  Eigen::VectorXd NaturalGradient() const;
  // w = (1−γ)F⁻¹∇J: the compatible weights LSTD-Q targets (A^π = ∇log πᵀw, eq. 13–17).
  Eigen::VectorXd CompatibleWeights() const;

  // V^π(x) = xᵀPx + c (eq. 2), Q^π(x,u) (eq. 1, 3) and A^π = Q^π − V^π (eq. 14).
  double V(const Eigen::VectorXd& x) const;
  double Q(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  double A(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;

  const Eigen::MatrixXd& P() const { return P_; }
  double value_constant() const { return c_; }
  // E_{d^π}[x] = (1−γ)(I − γA_K)⁻¹μ_0 and E_{d^π}[xxᵀ] = (1−γ)S of the normalised d^π.
  Eigen::VectorXd StateMean() const;
  Eigen::MatrixXd StateSecondMoment() const { return (1.0 - gamma_) * S_; }
  // √γ·ρ(A + BK) < 1, and the relative residuals of the two Stein solves.
  double discounted_radius() const { return discounted_radius_; }
  double value_residual() const { return value_residual_; }
  double moment_residual() const { return moment_residual_; }
  const ClosedLoop& closed_loop() const { return loop_; }
  const LinearQuadraticSystem& system() const { return system_; }

 private:
  LinearQuadraticSystem system_;
  LqPolicyCoordinates policy_;
  ClosedLoop loop_;
  double gamma_;
  double discounted_radius_ = 0.0;
  Eigen::MatrixXd P_, S_, fisher_;
  double c_ = 0.0, J_ = 0.0, value_residual_ = 0.0, moment_residual_ = 0.0;
  Eigen::VectorXd gradient_;
};

// J(K, σ) for a gain K and exploration σ given directly (σ_i ≥ 0; σ = σ_min is the limit
// η → ∞ of the parameterised policy). @throws as DiscountedLqReference.
double DiscountedCost(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
                      const Eigen::VectorXd& sigma);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_DISCOUNTED_LQ_REFERENCE_H_
