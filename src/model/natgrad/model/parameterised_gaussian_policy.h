// A Gaussian policy whose mean is linear in the state and whose covariance does not depend on
// it, in a parameterisation of the user's own, θ ∈ R^d ↦ (K(θ), Σ(θ)):
//
//   π_θ(u|x) = N(u | K(θ)x, Σ(θ)),
//
// given at one θ by its value and first derivatives: the gain Jacobian D = ∂vec K/∂θ
// (m·n × d; vec K row-major as in natgrad's own θ, row i·n + j is K_ij) and the covariance
// derivatives S_p = ∂Σ/∂θ_p (m × m, symmetric). All the score, the Fisher matrix and the
// gradient of any cost need follows by the chain rule from the closed forms in (K, Σ)
// (docs/derivations.md, "Any parameterisation of the Gaussian policy"), with e = u − Kx:
//
//   ∇_θ log π(u|x) = Dᵀ vec(Σ⁻¹e xᵀ) + [½ tr((Σ⁻¹eeᵀΣ⁻¹ − Σ⁻¹) S_p)]_p
//   F(θ, x)        = Dᵀ(Σ⁻¹ ⊗ xxᵀ)D + [½ tr(Σ⁻¹S_pΣ⁻¹S_q)]_pq                (eq. 19)
//   ∇_θ J          = Dᵀ vec(∂J/∂K) + [tr(∂J/∂Σ · S_p)]_p    (∂J/∂Σ symmetric, dJ = tr(∂J/∂Σ dΣ))
//
// The mean and the covariance part of F are uncoupled (odd moments of e vanish), so a θ_p
// may move K and Σ together. Immutable. GaussianParameterisation builds the common maps.
#ifndef NATGRAD_MODEL_PARAMETERISED_GAUSSIAN_POLICY_H_
#define NATGRAD_MODEL_PARAMETERISED_GAUSSIAN_POLICY_H_

#include <memory>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace natgrad {

class ParameterisedGaussianPolicy {
 public:
  // @throws std::invalid_argument (naming the argument and the rule) if K is empty, an entry
  //   is not finite, Σ is not m×m, symmetric and positive definite (its Cholesky factor must
  //   exist), the gain Jacobian is not m·n × d, or the covariance derivatives are not d
  //   symmetric m×m matrices.
  ParameterisedGaussianPolicy(Eigen::MatrixXd K, Eigen::MatrixXd covariance,
                              Eigen::MatrixXd gain_jacobian,
                              std::vector<Eigen::MatrixXd> covariance_derivatives);

  Eigen::Index ParameterCount() const { return state_->gain_jacobian.cols(); }
  Eigen::Index state_dim() const { return state_->K.cols(); }
  Eigen::Index action_dim() const { return state_->K.rows(); }
  const Eigen::MatrixXd& K() const { return state_->K; }
  const Eigen::MatrixXd& Covariance() const { return state_->covariance; }
  // L with Σ = LLᵀ, lower triangular.
  Eigen::MatrixXd CovarianceFactor() const { return state_->factor.matrixL(); }
  const Eigen::MatrixXd& GainJacobian() const { return state_->gain_jacobian; }
  const std::vector<Eigen::MatrixXd>& CovarianceDerivatives() const { return state_->derivatives; }

  // The same policy with only the parameters `free` (indices into θ, in the order given)
  // left to vary, the rest frozen: the columns of D and the S_p of those indices.
  // @throws std::invalid_argument if an index is outside [0, d) or repeated.
  ParameterisedGaussianPolicy Restricted(const std::vector<Eigen::Index>& free) const;

  // Kx, and the action Kx + Lε for standard normal noise ε.
  Eigen::VectorXd Mean(const Eigen::VectorXd& x) const;
  Eigen::VectorXd Action(const Eigen::VectorXd& x, const Eigen::VectorXd& epsilon) const;
  // log π(u|x), including the −(m/2)·log 2π constant.
  double LogDensity(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  // ∇_θ log π(u|x), as above.
  Eigen::VectorXd Score(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  // Σ_x w_x F(θ, x) for a state second moment M = Σ_x w_x xxᵀ (n×n) and total weight
  // count = Σ_x w_x: Dᵀ(Σ⁻¹ ⊗ M)D + count·[½ tr(Σ⁻¹S_pΣ⁻¹S_q)]. @throws if M is not n×n.
  Eigen::MatrixXd StateMomentFisher(const Eigen::MatrixXd& M, double count) const;
  // Dᵀ vec(dJ_dK) + [tr(dJ_dSigma·S_p)]_p for dJ_dK (m×n) and dJ_dSigma (m×m).
  Eigen::VectorXd ChainGradient(const Eigen::MatrixXd& dJ_dK,
                                const Eigen::MatrixXd& dJ_dSigma) const;

 private:
  // One immutable state that copies share (a 1 830-parameter policy holds tens of MB).
  struct State {
    Eigen::MatrixXd K, covariance, gain_jacobian;
    std::vector<Eigen::MatrixXd> derivatives;
    Eigen::LLT<Eigen::MatrixXd> factor;
    Eigen::MatrixXd precision;  // Σ⁻¹
    // D as a sparse matrix and the parameters with S_p ≠ 0: most maps move each gain by one
    // parameter and Σ by a few, so the chain rule costs O(nnz(D)·m·n) and O(active²), not
    // O(d²·m·n).
    Eigen::SparseMatrix<double> sparse_jacobian;
    std::vector<Eigen::Index> covariance_active;
    // Constants of every score and log-density: tr(Σ⁻¹S_p) of the active parameters, in
    // their order, and log det Σ.
    std::vector<double> precision_traces;
    double log_det = 0.0;
  };
  std::shared_ptr<const State> state_;
};

}  // namespace natgrad

#endif  // NATGRAD_MODEL_PARAMETERISED_GAUSSIAN_POLICY_H_
