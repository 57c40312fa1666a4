// A discrete dynamic movement primitive for one DOF: the paper's eq. 30, q̇_d = h(q_d, z, g, τ, θ),
// in the form of its refs. [16, 17] (Ijspeert, Nakanishi & Schaal 2003):
//
//   τ ż = α_z(β_z(g − y) − z) + f(x),   τ ẏ = z,   τ ẋ = −α_x x,   x(0) = 1,   z(0) = 0,
//   f(x) = (g − y_0) Σ_i φ_i(x) w_i   (GaussianBasis),
//
// with q_d = y and q̇_d = z/τ. It is sampled at t_k = k·dt, k = 0 … N, with the phase exact,
// x_k = exp(−α_x k dt/τ), f_k = f(x_k), and the transformation system stepped by semi-implicit
// Euler,
//
//   z_{k+1} = z_k + (dt/τ)(α_z(β_z(g − y_k) − z_k) + f_k),   y_{k+1} = y_k + (dt/τ) z_{k+1}.
//
// The step is linear in s = (y − g, z) with input f_k (TransitionMatrices), which makes every
// quadratic cost of the trajectory an open-loop LQ problem (docs/dmp.md). Immutable.
#ifndef NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_
#define NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_

#include <Eigen/Core>

#include "natgrad/dmp/gaussian_basis.h"

namespace natgrad {

// The constants of Ijspeert et al. (2003, 2013): β_z = α_z/4 makes the transformation system
// critically damped; α_x = α_z/3 leaves x(τ) = e^{−25/3} ≈ 2.4e-4 at the movement's end.
struct DmpConstants {
  double alpha_z = 25.0;
  double beta_z = 25.0 / 4.0;
  double alpha_x = 25.0 / 3.0;
};

// Samples k = 0 … N of q_d, q̇_d and q̈_d = ż/τ (q̈_d at N uses f_N).
struct DmpTrajectory {
  double dt;
  Eigen::VectorXd position, velocity, acceleration;
};

class MovementPrimitive {
 public:
  // @throws std::invalid_argument if a constant, τ or dt is not finite and > 0, or steps < 1.
  MovementPrimitive(DmpConstants constants, GaussianBasis basis, double tau, double dt, int steps);

  const DmpConstants& constants() const { return constants_; }
  const GaussianBasis& basis() const { return basis_; }
  double tau() const { return tau_; }
  double dt() const { return dt_; }
  int steps() const { return steps_; }  // N
  Eigen::Index weight_count() const { return basis_.size(); }

  // x_0 … x_N.
  Eigen::VectorXd Phase() const;
  // Φ, (N + 1) × n: row k is (g − y_0) φ(x_k)ᵀ, so that f = Φw.
  Eigen::MatrixXd Features(double y0, double g) const;

  // The trajectory of weights w. @throws std::invalid_argument if w has the wrong size.
  DmpTrajectory Rollout(double y0, double g, const Eigen::VectorXd& weights) const;
  // The trajectory of any forcing sequence f_0 … f_N.
  // @throws std::invalid_argument if it has not N + 1 entries or is not finite.
  DmpTrajectory RolloutForcing(double y0, double g, const Eigen::VectorXd& forcing) const;

  // (A, B) of s_{k+1} = A s_k + B f_k, s = (y − g, z), for the step above.
  Eigen::Matrix2d TransitionMatrix() const;
  Eigen::Vector2d InputMatrix() const;

  // The step above for any scalar type: positions y_0 … y_N from forcing f_0 … f_{N−1}.
  template <typename T>
  static void IntegratePositions(const DmpConstants& c, const T& tau, double dt, double y0,
                                 double g, const T* forcing, int steps, T* position);

 private:
  DmpConstants constants_;
  GaussianBasis basis_;
  double tau_, dt_;
  int steps_;
};

template <typename T>
void MovementPrimitive::IntegratePositions(const DmpConstants& c, const T& tau, double dt,
                                           double y0, double g, const T* forcing, int steps,
                                           T* position) {
  const T h = dt / tau;
  T y(y0), z(0.0);
  position[0] = y;
  for (int k = 0; k < steps; ++k) {
    z += h * (c.alpha_z * (c.beta_z * (g - y) - z) + forcing[k]);
    y += h * z;
    position[k + 1] = y;
  }
}

}  // namespace natgrad

#endif  // NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_
