// A discrete-time linear system with Gaussian noise and quadratic cost (paper, section 4.1):
//
//   x_{t+1} = A x_t + B u_t + w_t,   w_t ~ N(0, Σ_T),   x_0 ~ N(μ_0, Σ_0),
//   c(x, u) = xᵀQx + uᵀRu   (a cost: learners minimise it, see docs/conventions.md),
//
// discounted by γ ∈ (0, 1]. Immutable: validated once on construction.
#ifndef NATGRAD_MODEL_LINEAR_QUADRATIC_SYSTEM_H_
#define NATGRAD_MODEL_LINEAR_QUADRATIC_SYSTEM_H_

#include <Eigen/Core>

namespace natgrad {

class LinearQuadraticSystem {
 public:
  // @throws std::invalid_argument naming the field and the rule when: A is not n×n or B not
  //   n×m (n, m ≥ 1); Q, R, Σ_0, Σ_T, μ_0 have the wrong size or non-finite entries; Q, Σ_0 or
  //   Σ_T is not symmetric positive semi-definite; R is not symmetric positive definite;
  //   γ ∉ (0, 1].
  LinearQuadraticSystem(Eigen::MatrixXd A, Eigen::MatrixXd B, Eigen::MatrixXd Q, Eigen::MatrixXd R,
                        Eigen::MatrixXd Sigma0, Eigen::MatrixXd SigmaT, Eigen::VectorXd mu0,
                        double gamma);

  // The same system with another discount factor or transition noise covariance Σ_T.
  // @throws as the constructor.
  LinearQuadraticSystem WithGamma(double gamma) const;
  LinearQuadraticSystem WithTransitionNoise(Eigen::MatrixXd SigmaT) const;

  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::MatrixXd& B() const { return B_; }
  const Eigen::MatrixXd& Q() const { return Q_; }
  const Eigen::MatrixXd& R() const { return R_; }
  const Eigen::MatrixXd& Sigma0() const { return Sigma0_; }
  const Eigen::MatrixXd& SigmaT() const { return SigmaT_; }
  const Eigen::VectorXd& mu0() const { return mu0_; }
  double gamma() const { return gamma_; }
  Eigen::Index state_dim() const { return A_.rows(); }
  Eigen::Index action_dim() const { return B_.cols(); }

  // c(x, u) = xᵀQx + uᵀRu.
  double Cost(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;

 private:
  Eigen::MatrixXd A_, B_, Q_, R_, Sigma0_, SigmaT_;
  Eigen::VectorXd mu0_;
  double gamma_;
};

}  // namespace natgrad

#endif  // NATGRAD_MODEL_LINEAR_QUADRATIC_SYSTEM_H_
