// The critic of the Natural Actor-Critic with LSTD-Q(λ) (Table 1, steps 4.1–4.3 and 5.2):
//
//   φ̂_t = [φ(x_t); ∇log π(u_t|x_t)],  φ̃_t = [φ(x_{t+1}); 0]                       (eq. 29)
//   z ← λz + φ̂_t,  A ← A + z(φ̂_t − γφ̃_t)ᵀ,  b ← b + z c_t,  [v; w] = A⁻¹b,
//   after an actor step z ← βz, A ← βA, b ← βb.
//
// A starts at 0 as in the paper, so no prior biases the solution. Until A has seen d
// transitions (d = dim φ̂), and while the column-pivoted QR of the row- and column-equilibrated
// A finds it numerically singular (some |R_ii| ≤ d·ε·|R_11|; equilibrated so that badly scaled
// features do not count as singular), v and w are 0. Otherwise [v; w] comes from that QR, a
// backward-stable solve; while A is not too ill-conditioned (|R_dd/R_11| ≥ 1e-12) the next
// solutions come from A⁻¹ kept current by the Sherman–Morrison formula for the rank-one update
// z(φ̂ − γφ̃)ᵀ, O(d²) per transition, with A refactorised (O(d³)) at every power of two of the
// transitions since the restart, every `refresh_interval` transitions, and when the update is
// ill-conditioned, to stop round-off drift. A more ill-conditioned A is refactorised at every
// transition: the states of a high-gain policy without transition noise lie so close to a
// subspace that their quadratic features are nearly collinear (κ(A) ≈ 1e14), and rank-one
// updates of such an inverse drift far enough to turn w around (docs/learners.md).
// `rank_one = false` refactorises at every transition: the naive reference the benchmark
// compares against.
#ifndef NATGRAD_ESTIMATORS_LSTDQ_CRITIC_H_
#define NATGRAD_ESTIMATORS_LSTDQ_CRITIC_H_

#include <Eigen/Core>
#include <Eigen/QR>

#include "natgrad/math/regularised_solve.h"

namespace natgrad {

struct LstdqOptions {
  double gamma = 0.95;
  double lambda = 0.0;  // eligibility rate λ ∈ [0, 1]
  bool rank_one = true;
  long long refresh_interval = 4096;

  // @throws std::invalid_argument naming the field: γ ∈ (0, 1], λ ∈ [0, 1],
  //   refresh_interval ≥ 1.
  void Validate() const;
};

class LstdqCritic {
 public:
  // @throws std::invalid_argument if a dimension is < 1, or as LstdqOptions::Validate.
  LstdqCritic(Eigen::Index value_features, Eigen::Index parameter_count, LstdqOptions options);

  // One transition: φ(x_t), ∇log π(u_t|x_t), c_t, φ(x_{t+1}).
  // @throws std::invalid_argument if a vector has the wrong size or is not finite.
  void Update(const Eigen::VectorXd& phi, const Eigen::VectorXd& score, double cost,
              const Eigen::VectorXd& phi_next);
  // z ← 0: the trajectory was broken (a reset to a new start state).
  void ResetTrace() { z_.setZero(); }
  // Step 5.2 (β = 0 restarts from A = 0). @throws std::invalid_argument unless β ∈ [0, 1].
  void Forget(double beta);

  // The current critic: V^π(x) ≈ φ(x)ᵀv, A^π(x, u) ≈ ∇log πᵀw; w is the compatible
  // weight vector, (1−γ)F⁻¹∇J in the limit (docs/conventions.md). Both 0 while A is singular.
  bool solved() const { return solved_; }
  Eigen::VectorBlock<const Eigen::VectorXd> v() const { return solution_.head(value_features_); }
  Eigen::VectorBlock<const Eigen::VectorXd> w() const {
    return solution_.tail(solution_.size() - value_features_);
  }
  // The condition number of A (by SVD, O(d³): call it for diagnostics, not every step);
  // regularisation is always 0 (none is applied).
  SolveDiagnostics Diagnostics() const;
  long long transitions() const { return transitions_; }
  // The statistics of step 4.2 as accumulated (sums, not means; scaled by β after Forget):
  // the solution solves A [v; w] = b.
  const Eigen::MatrixXd& A() const { return A_; }
  const Eigen::VectorXd& b() const { return b_; }

 private:
  void UpdateInverse();  // Sherman–Morrison with z_ and difference_, or Factorise
  void Factorise();      // [v; w] by QR of the equilibrated A, and A⁻¹ if well conditioned

  Eigen::Index value_features_;
  LstdqOptions options_;
  Eigen::MatrixXd A_, A_inverse_;
  Eigen::VectorXd b_, z_, solution_;
  Eigen::VectorXd phi_hat_, difference_, Ainv_z_;  // per-transition scratch
  Eigen::RowVectorXd dT_Ainv_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;  // of the equilibrated A
  long long transitions_ = 0, since_refresh_ = 0, since_restart_ = 0;
  bool solved_ = false;           // A numerically invertible, [v; w] = A⁻¹b
  bool inverse_current_ = false;  // A_inverse_ is A⁻¹: the next step may be rank-one
};

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_LSTDQ_CRITIC_H_
