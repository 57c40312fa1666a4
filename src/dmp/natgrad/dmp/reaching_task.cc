#include "natgrad/dmp/reaching_task.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

ReachingTask::ReachingTask(MovementPrimitive primitive, double start, double goal,
                           ReachingCostWeights weights, ForcingExploration exploration,
                           double sigma)
    : primitive_(std::move(primitive)),
      start_(start),
      goal_(goal),
      weights_(weights),
      exploration_(exploration),
      sigma_(sigma) {
  if (!(std::isfinite(start) && std::isfinite(goal) && start != goal)) {
    throw std::invalid_argument("a reaching task needs finite start and goal that differ, got " +
                                FormatNumber(start) + " and " + FormatNumber(goal));
  }
  RequireInClosedInterval("velocity cost weight c1", weights.c1, 0.0, HUGE_VAL);
  RequireInClosedInterval("goal cost weight c2", weights.c2, 0.0, HUGE_VAL);
  RequirePositive("exploration sigma", sigma);
  velocity_weight_ = weights.c1 * (weights.velocity_per_sample ? 1.0 : primitive_.dt());
  Phi_ = primitive_.Features(start_, goal_);
  const Eigen::MatrixXd Phi = Phi_.topRows(primitive_.steps());
  Lc_ = Eigen::LLT<Eigen::MatrixXd>(Phi.transpose() * Phi).matrixL();
}

Eigen::VectorXd ReachingTask::StepCosts(const DmpTrajectory& trajectory) const {
  const int N = primitive_.steps();
  RequireShape("trajectory positions", trajectory.position, N + 1, 1);
  RequireShape("trajectory velocities", trajectory.velocity, N + 1, 1);
  Eigen::VectorXd costs = velocity_weight_ * trajectory.velocity.tail(N).cwiseAbs2();
  const double miss = trajectory.position(N) - goal_;
  costs(N - 1) += weights_.c2 * miss * miss;
  return costs;
}

double ReachingTask::Cost(const DmpTrajectory& trajectory) const {
  return StepCosts(trajectory).sum();
}

double ReachingTask::Cost(const Eigen::VectorXd& w) const {
  return Cost(primitive_.Rollout(start_, goal_, w));
}

ReachingEpisode ReachingTask::Sample(const Eigen::VectorXd& w, RandomEngine& engine) const {
  RequireShape("DMP weights", w, primitive_.weight_count(), 1);
  const int N = primitive_.steps();
  const Eigen::Index p = w.size();
  Eigen::VectorXd forcing = Phi_ * w;
  Eigen::MatrixXd scores = Eigen::MatrixXd::Zero(p, N);
  if (exploration_ == ForcingExploration::kPerStep) {
    const Eigen::VectorXd xi = StandardNormalVector(N, engine);
    forcing.head(N) += sigma_ * xi;
    // ∇_w log N(f_k | φ_kᵀw, σ²) = φ_k (f_k − φ_kᵀw)/σ² = φ_k ξ_k/σ.
    scores = Phi_.topRows(N).transpose() * (xi / sigma_).asDiagonal();
  } else {
    const Eigen::VectorXd xi = StandardNormalVector(p, engine);
    const Eigen::VectorXd delta = sigma_ * Lc_.transpose().triangularView<Eigen::Upper>().solve(xi);
    forcing += Phi_ * delta;
    // ∇_w log N(δ | 0, σ²(ΦᵀΦ)⁻¹) at w + δ = (ΦᵀΦ/σ²)δ = L_c ξ/σ.
    scores.col(0) = Lc_ * xi / sigma_;
  }
  ReachingEpisode episode{primitive_.RolloutForcing(start_, goal_, forcing), {}};
  episode.scored = {.scores = std::move(scores),
                    .discounted_costs = StepCosts(episode.trajectory),
                    .start_features = {}};  // one fixed start state: the constant suffices
  return episode;
}

reference::OpenLoopLqProblem ReachingTask::LqProblem() const {
  const int N = primitive_.steps();
  const double tau = primitive_.tau();
  reference::OpenLoopLqProblem problem{
      .A = primitive_.TransitionMatrix(),
      .B = primitive_.InputMatrix(),
      .s0 = Eigen::Vector2d(start_ - goal_, 0.0),
      .Phi = Phi_.topRows(N),
      .L = Eigen::MatrixXd(),
      .Q = Eigen::Vector2d(0.0, velocity_weight_ / (tau * tau)).asDiagonal(),
      .Q_N = Eigen::Vector2d(weights_.c2, 0.0).asDiagonal()};
  if (exploration_ == ForcingExploration::kPerStep) {
    problem.L = sigma_ * Eigen::MatrixXd::Identity(N, N);
  } else {
    problem.L =
        sigma_ * Lc_.triangularView<Eigen::Lower>().solve(problem.Phi.transpose()).transpose();
  }
  return problem;
}

ReachingTask UnitReach(ForcingExploration exploration) {
  const DmpConstants c;
  return ReachingTask(
      MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100), 0.0, 1.0,
      ReachingCostWeights{}, exploration, 3.0);
}

}  // namespace natgrad
