// The paper's Gaussian linear policy (section 4.1), for any state dimension n and action
// dimension m:
//
//   π(u|x) = N(u | Kx, diag(σ²)),   σ_i = σ_min + 1/(1 + exp(η_i)),
//   θ = [vec K; η],  vec K row-major: θ_{i·n+j} = K_ij (i < m, j < n), then θ_{m·n+i} = η_i.
//
// σ_i runs from σ_min (η_i → +∞) to σ_min + 1 (η_i → −∞). Immutable.
#ifndef NATGRAD_MODEL_GAUSSIAN_LINEAR_POLICY_H_
#define NATGRAD_MODEL_GAUSSIAN_LINEAR_POLICY_H_

#include <Eigen/Core>

namespace natgrad {

class GaussianLinearPolicy {
 public:
  // @throws std::invalid_argument if K or η has non-finite entries, η.size() ≠ K.rows(), K is
  //   empty, or σ_min is not finite and > 0.
  GaussianLinearPolicy(Eigen::MatrixXd K, Eigen::VectorXd eta, double sigma_min);

  // θ = [vec K (row-major); η] for an n-state, m-action policy.
  // @throws std::invalid_argument if n or m < 1, m·n + m overflows, θ.size() ≠ m·n + m, or as
  //   the constructor.
  static GaussianLinearPolicy FromTheta(const Eigen::VectorXd& theta, Eigen::Index state_dim,
                                        Eigen::Index action_dim, double sigma_min);

  Eigen::VectorXd Theta() const;
  Eigen::Index ParameterCount() const { return K_.size() + eta_.size(); }
  Eigen::Index state_dim() const { return K_.cols(); }
  Eigen::Index action_dim() const { return K_.rows(); }
  static Eigen::Index GainIndex(Eigen::Index i, Eigen::Index j, Eigen::Index state_dim) {
    return i * state_dim + j;
  }
  Eigen::Index EtaIndex(Eigen::Index i) const { return K_.size() + i; }

  const Eigen::MatrixXd& K() const { return K_; }
  const Eigen::VectorXd& eta() const { return eta_; }
  double sigma_min() const { return sigma_min_; }

  // σ(η), dσ/dη = −s(1−s) and d²σ/dη² = s(1−s)(1−2s), with s = 1/(1+exp(η)) evaluated
  // without overflow for any finite η.
  const Eigen::VectorXd& Sigma() const { return sigma_; }
  const Eigen::VectorXd& SigmaDerivative() const { return sigma_derivative_; }
  Eigen::VectorXd SigmaSecondDerivative() const;

  // The mean action Kx, and the action Kx + σ∘ε for standard normal noise ε.
  Eigen::VectorXd Mean(const Eigen::VectorXd& x) const;
  Eigen::VectorXd Action(const Eigen::VectorXd& x, const Eigen::VectorXd& epsilon) const;

  // log π(u|x), including the −(m/2)·log 2π constant.
  double LogDensity(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  // ∇_θ log π(u|x): ∂/∂K_ij = e_i x_j/σ_i², ∂/∂η_i = (e_i²/σ_i³ − 1/σ_i)·σ_i', e = u − Kx.
  Eigen::VectorXd Score(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  // ∇²_θ log π(u|x) (docs/derivations.md, "Policy").
  Eigen::MatrixXd ScoreHessian(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;
  // Point Fisher matrix F(θ, x) = ∫ π ∇log π ∇log πᵀ du (eq. 19), in closed form:
  // block-diagonal, xxᵀ/σ_i² for row i of K and 2(σ_i'/σ_i)² for η_i.
  Eigen::MatrixXd PointFisher(const Eigen::VectorXd& x) const;
  // Σ_x w_x F(θ, x) for a state second moment M = Σ_x w_x xxᵀ and total weight Σ_x w_x = count
  // (F(θ, x) is quadratic in x): blocks M/σ_i² for the rows of K, count·2(σ_i'/σ_i)² for η.
  // @throws std::invalid_argument if M is not n×n.
  Eigen::MatrixXd StateMomentFisher(const Eigen::MatrixXd& M, double count) const;

 private:
  Eigen::MatrixXd K_;
  Eigen::VectorXd eta_;
  double sigma_min_;
  Eigen::VectorXd sigma_, sigma_derivative_;  // σ(η) and dσ/dη, fixed with η
};

}  // namespace natgrad

#endif  // NATGRAD_MODEL_GAUSSIAN_LINEAR_POLICY_H_
