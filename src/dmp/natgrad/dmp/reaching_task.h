// The paper's reaching task for one DOF (section 4.2): a movement primitive from q_{d,0} = y_0
// towards the goal g, scored by
//
//   C = c_1·Δ·Σ_{k=1}^{N} q̇²_{d,k} + c_2·(q_{d,N} − g)²,   c_1 = 1, c_2 = 1000, γ = 1,
//
// with Δ = 1 (the paper's sum over samples, the default) or Δ = dt (a Riemann sum of ∫q̇² dt,
// independent of the sampling rate). The paper prints the last term c_2(q_{d,N} − g)
// unsquared, which is unbounded below: it is squared here (docs/dmp.md, which also shows what
// the choice of Δ does to the optimum and to learning).
//
// Exploration is a Gaussian policy on the forcing term, f_{0:N−1} = Φw + Lξ, ξ ~ N(0, I):
//   kPerStep:     L = σI, white noise of standard deviation σ on every f_k;
//   kFeatureSpan: L = σΦL_c⁻ᵀ with ΦᵀΦ = L_cL_cᵀ: the same white noise projected on the span of
//                 the features, i.e. perturbed weights w + δ, δ ~ N(0, σ²(ΦᵀΦ)⁻¹), drawn once
//                 per episode; the noise the weights cannot express is left out.
// Both have the Fisher matrix F = ΦᵀΦ/σ² (Φ here: rows 0 … N − 1 of the primitive's features).
#ifndef NATGRAD_DMP_REACHING_TASK_H_
#define NATGRAD_DMP_REACHING_TASK_H_

#include <Eigen/Core>

#include "natgrad/dmp/movement_primitive.h"
#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/rollout/scored_episode.h"

namespace natgrad {

struct ReachingCostWeights {
  double c1 = 1.0;
  double c2 = 1000.0;
  bool velocity_per_sample = true;  // Δ = 1; false: Δ = dt
};

enum class ForcingExploration { kPerStep, kFeatureSpan };

// One explored movement: the executed trajectory and its scored episode (score columns
// ∇_w log π per step, for kFeatureSpan all in column 0; per-step costs c_1·Δ·q̇²_{k+1}, with
// the goal term added to the last).
struct ReachingEpisode {
  DmpTrajectory trajectory;
  EpisodeScores scored;
};

class ReachingTask {
 public:
  // @throws std::invalid_argument if start = goal (the forcing term vanishes), a cost weight is
  //   negative or not finite, or σ is not finite and > 0.
  ReachingTask(MovementPrimitive primitive, double start, double goal, ReachingCostWeights weights,
               ForcingExploration exploration, double sigma);

  const MovementPrimitive& primitive() const { return primitive_; }
  double start() const { return start_; }
  double goal() const { return goal_; }
  double sigma() const { return sigma_; }
  ForcingExploration exploration() const { return exploration_; }

  // C of a trajectory of this primitive. @throws std::invalid_argument for another length.
  double Cost(const DmpTrajectory& trajectory) const;
  // C of the noise-free movement of w.
  double Cost(const Eigen::VectorXd& w) const;
  // One episode of the exploring policy around w.
  // @throws std::invalid_argument if w has the wrong size.
  ReachingEpisode Sample(const Eigen::VectorXd& w, RandomEngine& engine) const;

  // The task as an open-loop LQ problem with s = (q_d − g, z): Q = diag(0, c_1·Δ/τ²) since
  // q̇_d = z/τ, Q_N = diag(c_2, 0).
  reference::OpenLoopLqProblem LqProblem() const;

 private:
  // c_1·Δ·q̇²_{k+1} for k = 0 … N − 1, with the goal term added to the last.
  Eigen::VectorXd StepCosts(const DmpTrajectory& trajectory) const;

  MovementPrimitive primitive_;
  double start_, goal_;
  ReachingCostWeights weights_;
  double velocity_weight_;  // c_1·Δ
  ForcingExploration exploration_;
  double sigma_;
  Eigen::MatrixXd Phi_;  // all N + 1 rows
  Eigen::MatrixXd Lc_;   // Cholesky factor of Φ_{0:N−1}ᵀΦ_{0:N−1} (kFeatureSpan)
};

// The one-DOF reach the estimator checks and the estimator-quality study share: 10 evenly
// timed basis functions, τ = 0.5 s in N = 100 steps of 5 ms, from 0 to 1, the default cost
// weights, exploration σ = 3 (three times the reach).
ReachingTask UnitReach(ForcingExploration exploration = ForcingExploration::kFeatureSpan);

}  // namespace natgrad

#endif  // NATGRAD_DMP_REACHING_TASK_H_
