// Closed-form ground truth of an open-loop Gaussian input sequence on a linear system with a
// quadratic cost: the task of a movement primitive whose forcing term explores (docs/dmp.md).
// With N inputs u = (u_0 … u_{N−1}), features Φ (N × p) and exploration factor L (N × r, full
// column rank, span Φ ⊆ span L):
//
//   s_{k+1} = A s_k + B u_k,   u = Φw + Lξ,   ξ ~ N(0, I_r),
//   C = Σ_{k=1}^{N} s_kᵀQ s_k + s_Nᵀ Q_N s_N.
//
// Stacking s_{1:N} = s⁰ + G u (s⁰_k = A^k s_0, G_{kj} = A^{k−1−j}B for j < k) and Q̄ = blkdiag(Q …
// Q, Q + Q_N), the cost is quadratic in w:
//
//   J(w) = E[C] = (s⁰ + GΦw)ᵀQ̄(s⁰ + GΦw) + tr(LᵀGᵀQ̄GL),
//   ∇J(w) = Hw + b,   H = 2ΦᵀGᵀQ̄GΦ,   b = 2ΦᵀGᵀQ̄s⁰,
//   F = (L⁺Φ)ᵀ(L⁺Φ)   (the Fisher information of ξ = L⁺(u − Φw) about w),
//
// so w* = −H⁻¹b, and the natural gradient is F⁻¹∇J. O(N²·(p + r)) on construction.
#ifndef NATGRAD_REFERENCE_OPEN_LOOP_LQ_REFERENCE_H_
#define NATGRAD_REFERENCE_OPEN_LOOP_LQ_REFERENCE_H_

#include <Eigen/Core>

namespace natgrad::reference {

struct OpenLoopLqProblem {
  Eigen::MatrixXd A, B;    // n × n, n × 1: one input per step
  Eigen::VectorXd s0;      // s_0
  Eigen::MatrixXd Phi;     // N × p
  Eigen::MatrixXd L;       // N × r
  Eigen::MatrixXd Q, Q_N;  // n × n, symmetric positive semi-definite
};

class OpenLoopLqReference {
 public:
  // @throws std::invalid_argument if the shapes disagree, an entry is not finite, Q or Q_N is
  //   not symmetric positive semi-definite, L has not full column rank, or span Φ ⊄ span L.
  explicit OpenLoopLqReference(const OpenLoopLqProblem& problem);

  Eigen::Index parameter_count() const { return H_.rows(); }
  // J(w), ∇J(w), H; the quadratic cost's minimiser −H⁻¹b and J there.
  // @throws std::invalid_argument if w has the wrong size (J, Gradient, NaturalGradient).
  double J(const Eigen::VectorXd& w) const;
  Eigen::VectorXd Gradient(const Eigen::VectorXd& w) const;
  const Eigen::MatrixXd& Hessian() const { return H_; }
  const Eigen::MatrixXd& Fisher() const { return F_; }
  Eigen::VectorXd NaturalGradient(const Eigen::VectorXd& w) const;
  // @throws std::invalid_argument if H is singular (Φ has dependent columns on the cost).
  Eigen::VectorXd Minimiser() const;
  // tr(LᵀGᵀQ̄GL): what exploration adds to every J(w).
  double ExplorationCost() const { return exploration_cost_; }
  // The mean states s_1 … s_N of w (row k − 1 is s_kᵀ), a route to J independent of H and b.
  Eigen::MatrixXd MeanStates(const Eigen::VectorXd& w) const;

 private:
  OpenLoopLqProblem problem_;
  Eigen::MatrixXd H_, F_;
  Eigen::VectorXd b_;
  double c_, exploration_cost_;
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_OPEN_LOOP_LQ_REFERENCE_H_
