// One policy-iteration step of a Gaussian linear policy on an LQ system, driven by compatible
// weights w: the ideal actor of an information-bound test, limited only by its critic.
//
// With H = R + γBᵀPB and E = HK + γBᵀPA (P of V^π, eq. 2), the advantage is
// A^π(x, u) = (u − Kx)ᵀH(u − Kx) + 2(u − Kx)ᵀEx − σ-terms, and its compatible projection has
// gain weights w_K = 2σ_i²E_i for row i (w = (1 − γ)F⁻¹∇J, ∇_K J = 2ES, F_KK = (1 − γ)S/σ_i²).
// The greedy policy of Q^π is u = K'x with
//
//   K' = K − H⁻¹E,   E_i = w_{K,i}/(2σ_i²),
//
// which for the exact w is policy iteration, K' = −γH⁻¹BᵀPA (Hewer's iteration, converging
// to the Riccati gain). The critic supplies only E; H is the exact curvature, which the
// compatible features cannot represent. η is kept.
#ifndef NATGRAD_LEARNERS_POLICY_IMPROVEMENT_H_
#define NATGRAD_LEARNERS_POLICY_IMPROVEMENT_H_

#include <Eigen/Core>
#include <Eigen/LU>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad {

// H is factorised once per policy, so many critics' w can be stepped from it.
class PolicyImprovement {
 public:
  // @throws std::invalid_argument if J(θ) does not exist or H is singular.
  PolicyImprovement(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy);

  // K' = K − H⁻¹E for the critic's w. @throws std::invalid_argument if w.size() ≠ θ.size().
  GaussianLinearPolicy Improve(const Eigen::VectorXd& w) const;

 private:
  GaussianLinearPolicy policy_;
  Eigen::FullPivLU<Eigen::MatrixXd> curvature_;  // of H
};

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_POLICY_IMPROVEMENT_H_
