// Fitting a movement primitive to a template trajectory (imitation, the paper's "first step";
// refs. [16, 17]). The template is sampled at the primitive's steps k = 0 … N: positions,
// velocities and accelerations of one DOF, from y_0 = its first position, towards the goal g.
//
//   FitByRegression (the oracle): the forcing term the template needs,
//     f_k = τ²ÿ_k − α_z(β_z(g − y_k) − τẏ_k),
//   fitted in closed form, by least squares over all k (f ≈ Φw; kGlobal) or by the locally
//   weighted regression of Ijspeert et al. (one weighted fit per kernel:
//   w_i = Σ_k s_k ψ_i(x_k) f_k / Σ_k s_k² ψ_i(x_k), s_k = x_k(g − y_0); kLocallyWeighted).
//
//   FitWithCeres: nonlinear least squares on the trajectory itself, Σ_k (y_k(w, τ, h) − y_k^demo)²
//     for k = 1 … N, y_k(·) the primitive's rollout, over w and optionally τ and the basis
//     widths h (Ceres, automatic derivatives), started from the kGlobal regression.
//     With τ and h fixed it is a linear least-squares problem (the rollout is linear in w) and
//     Ceres must find its exact minimiser; where the template is a rollout of the primitive,
//     both routes recover its weights.
#ifndef NATGRAD_DMP_DMP_FIT_H_
#define NATGRAD_DMP_DMP_FIT_H_

#include <string>

#include <Eigen/Core>

#include "natgrad/dmp/movement_primitive.h"

namespace natgrad {

enum class RegressionKind { kGlobal, kLocallyWeighted };

// @throws std::invalid_argument if the template has not N + 1 samples, is not finite, or
//   starts at the goal.
Eigen::VectorXd FitByRegression(const MovementPrimitive& primitive, const DmpTrajectory& demo,
                                double goal, RegressionKind kind);

struct DmpFitOptions {
  bool fit_tau = false;
  bool fit_widths = false;
  int max_iterations = 200;

  // @throws std::invalid_argument naming the field: max_iterations ≥ 1.
  void Validate() const;
};

struct DmpFitSummary {
  Eigen::VectorXd weights;
  double tau;
  Eigen::VectorXd widths;
  bool converged;             // Ceres reported convergence
  double rms_position_error;  // √(Σ_k (y_k − y_k^demo)²/N) at the solution
  int iterations;
  std::string message;  // Ceres' own report, one line
};

// @throws std::invalid_argument as FitByRegression or DmpFitOptions::Validate.
DmpFitSummary FitWithCeres(const MovementPrimitive& primitive, const DmpTrajectory& demo,
                           double goal, const DmpFitOptions& options = {});

// A minimum-jerk template from y_0 to g over the primitive's duration τ (Flash & Hogan 1985):
// y(t) = y_0 + (g − y_0)(10s³ − 15s⁴ + 6s⁵), s = t/τ, with its derivatives, sampled at k·dt.
DmpTrajectory MinimumJerkTemplate(const MovementPrimitive& primitive, double y0, double g);

}  // namespace natgrad

#endif  // NATGRAD_DMP_DMP_FIT_H_
