// A discrete dynamic movement primitive for one DOF: the paper's eq. 30, q̇_d = h(q_d, z, g, τ, θ),
// in the acceleration form with a first-order phase and (g − y_0) scaling of Ijspeert,
// Nakanishi, Hoffmann, Pastor & Schaal (Neural Computation 25, 2013), the later version of the
// paper's refs. [16, 17] (the NIPS 2003 form drives f by a second-order canonical system and
// scales it by that system's velocity):
//
//   τ ż = α_z(β_z(g − y) − z) + f(x),   τ ẏ = z,   τ ẋ = −α_x x,   x(0) = 1,   z(0) = 0,
//   f(x) = (g − y_0) Σ_i φ_i(x) w_i   (GaussianBasis),
//
// with q_d = y and q̇_d = z/τ. It is sampled at t_k = k·dt, k = 0 … N, the phase exact, and the
// transformation system stepped by one of two integrators (DmpIntegrator):
//
// - semi-implicit Euler with f_k = f(x(t_k)), first order:
//     z_{k+1} = z_k + (dt/τ)(α_z(β_z(g − y_k) − z_k) + f_k),   y_{k+1} = y_k + (dt/τ) z_{k+1};
// - the exact hold: f_k = f(x(t_k + dt/2)) held over step k, and s = (y − g, z) advanced by the
//   exact solution of the linear spring-damper ṡ = (1/τ)(N s + [0; 1] f),
//   N = [0, 1; −α_zβ_z, −α_z]:
//     s_{k+1} = E s_k + N⁻¹(E − I)[0; 1] f_k,   E = exp(N dt/τ),
//   with E in closed form (e^μ[cosh Δ·I + (sinh Δ/Δ)(N dt/τ − μI)], μ = −α_z dt/(2τ),
//   Δ² = (dt/τ)²(α_z²/4 − α_zβ_z); the critically damped β_z = α_z/4 has Δ = 0 and
//   E = e^{−ωdt}[1 + ωdt, dt/τ; −α_zβ_z dt/τ, 1 − ωdt], ω = α_z/(2τ)). It is exact for zero
//   weights at any dt, and second order in the forcing term's variation (the midpoint rule
//   for the forcing's convolution).
//
// Either step is linear in s with input f_k (TransitionMatrix, InputMatrix), which makes every
// quadratic cost of the trajectory an open-loop LQ problem (docs/dmp.md). Immutable.
#ifndef NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_
#define NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_

#include <array>
#include <cmath>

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

enum class DmpIntegrator {
  kExactHold,          // exact for a forcing term held over each step, second order; the default
  kSemiImplicitEuler,  // first order, the Euler step common in DMP codes; kept for comparison
};

// Samples k = 0 … N of q_d, q̇_d and q̈_d = ż/τ (q̈_d at k uses f_k: the value held over step
// k for the exact hold; q̈_d at N uses f_N).
struct DmpTrajectory {
  double dt;
  Eigen::VectorXd position, velocity, acceleration;
};

class MovementPrimitive {
 public:
  // @throws std::invalid_argument if a constant, τ or dt is not finite and > 0, or steps < 1.
  MovementPrimitive(DmpConstants constants, GaussianBasis basis, double tau, double dt, int steps,
                    DmpIntegrator integrator = DmpIntegrator::kExactHold);

  const DmpConstants& constants() const { return constants_; }
  const GaussianBasis& basis() const { return basis_; }
  double tau() const { return tau_; }
  double dt() const { return dt_; }
  int steps() const { return steps_; }  // N
  DmpIntegrator integrator() const { return integrator_; }
  Eigen::Index weight_count() const { return basis_.size(); }

  // The phases x_0 … x_N at which f_0 … f_N are taken: x(t_k), or for the exact hold
  // x(t_k + dt/2) for k < N and x(t_N).
  Eigen::VectorXd Phase() const;
  // x(t) at the time of f_k, for any scalar type (τ may be a Jet of automatic differentiation).
  template <typename T>
  static T ForcingPhase(const DmpConstants& c, DmpIntegrator integrator, const T& tau, double dt,
                        int k, int steps);
  // Φ, (N + 1) × n: row k is (g − y_0) φ(x_k)ᵀ, so that f = Φw.
  Eigen::MatrixXd Features(double y0, double g) const;

  // The trajectory of weights w. @throws std::invalid_argument if w has the wrong size.
  DmpTrajectory Rollout(double y0, double g, const Eigen::VectorXd& weights) const;
  // The trajectory of any forcing sequence f_0 … f_N.
  // @throws std::invalid_argument if it has not N + 1 entries or is not finite.
  DmpTrajectory RolloutForcing(double y0, double g, const Eigen::VectorXd& forcing) const;

  // (A, B) of s_{k+1} = A s_k + B f_k, s = (y − g, z), for the integrator's step.
  Eigen::Matrix2d TransitionMatrix() const;
  Eigen::Vector2d InputMatrix() const;

  // The same for any scalar type: {A_00, A_01, A_10, A_11, B_0, B_1}.
  template <typename T>
  static std::array<T, 6> StepMatrices(const DmpConstants& c, DmpIntegrator integrator,
                                       const T& tau, double dt);

  // The step for any scalar type: positions y_0 … y_N from forcing f_0 … f_{N−1}, and, if
  // `z` is not null, z_0 … z_N of the exact hold (the semi-implicit scheme leaves it alone:
  // its z_k is τ(y_k − y_{k−1})/dt).
  template <typename T>
  static void IntegratePositions(const DmpConstants& c, DmpIntegrator integrator, const T& tau,
                                 double dt, double y0, double g, const T* forcing, int steps,
                                 T* position, T* z = nullptr);

 private:
  DmpConstants constants_;
  GaussianBasis basis_;
  double tau_, dt_;
  int steps_;
  DmpIntegrator integrator_;
};

template <typename T>
T MovementPrimitive::ForcingPhase(const DmpConstants& c, DmpIntegrator integrator, const T& tau,
                                  double dt, int k, int steps) {
  using std::exp;
  const double t =
      (integrator == DmpIntegrator::kExactHold && k < steps ? k + 0.5 : double(k)) * dt;
  return exp(-c.alpha_x * t / tau);
}

template <typename T>
std::array<T, 6> MovementPrimitive::StepMatrices(const DmpConstants& c, DmpIntegrator integrator,
                                                 const T& tau, double dt) {
  const double k = c.alpha_z * c.beta_z, a = c.alpha_z;
  const T h = dt / tau;
  if (integrator == DmpIntegrator::kSemiImplicitEuler) {
    // z' = z + h(−k e − a z + f), e' = e + h z'.
    return {T(1.0) - h * h * k, h - h * h * a, -h * k, T(1.0) - h * a, h * h, h};
  }
  using std::cos, std::cosh, std::exp, std::sin, std::sinh, std::sqrt;
  // E = e^μ[cI + S(Nh − μI)] with c = cosh Δ, S = sinh Δ/Δ (cos, sin of |Δ| when Δ² < 0; the
  // series where |Δ| is small, exact to round-off below 1e-4).
  const T mu = -0.5 * a * h;
  const double shape = 0.25 * a * a - k;  // Δ² = h²·shape
  T cosine(1.0), sinc(1.0);
  const T delta = sqrt(T(std::abs(shape))) * h;
  if (std::abs(shape) * h * h > 1e-8) {
    cosine = shape > 0.0 ? cosh(delta) : cos(delta);
    sinc = shape > 0.0 ? sinh(delta) / delta : sin(delta) / delta;
  } else {
    const T d2 = shape * h * h;
    cosine = T(1.0) + 0.5 * d2;
    sinc = T(1.0) + d2 / 6.0;
  }
  const T scale = exp(mu);
  const T E00 = scale * (cosine - sinc * mu), E01 = scale * sinc * h, E10 = -scale * sinc * k * h,
          E11 = scale * (cosine - sinc * (a * h + mu));
  // N⁻¹(E − I)[0; 1] with N⁻¹ = (1/k)[−a, −1; k, 0].
  return {E00, E01, E10, E11, (T(1.0) - E11 - a * E01) / k, E01};
}

template <typename T>
void MovementPrimitive::IntegratePositions(const DmpConstants& c, DmpIntegrator integrator,
                                           const T& tau, double dt, double y0, double g,
                                           const T* forcing, int steps, T* position, T* z_out) {
  position[0] = T(y0);
  if (integrator == DmpIntegrator::kSemiImplicitEuler) {
    const T h = dt / tau;
    T y(y0), z(0.0);
    for (int k = 0; k < steps; ++k) {
      z += h * (c.alpha_z * (c.beta_z * (g - y) - z) + forcing[k]);
      y += h * z;
      position[k + 1] = y;
    }
    return;
  }
  const std::array<T, 6> m = StepMatrices(c, integrator, tau, dt);
  T e(y0 - g), z(0.0);
  if (z_out) z_out[0] = z;
  for (int k = 0; k < steps; ++k) {
    const T e_next = m[0] * e + m[1] * z + m[4] * forcing[k];
    z = m[2] * e + m[3] * z + m[5] * forcing[k];
    e = e_next;
    position[k + 1] = e + g;
    if (z_out) z_out[k + 1] = z;
  }
}

}  // namespace natgrad

#endif  // NATGRAD_DMP_MOVEMENT_PRIMITIVE_H_
