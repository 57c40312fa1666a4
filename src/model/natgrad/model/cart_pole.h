// The paper's linearised cart-pole (section 4.1), exactly as printed:
//
//   x = [x, ẋ, α, α̇]ᵀ,  A = [1 τ 0 0; 0 1 0 0; 0 0 1 τ; 0 0 ντ 1],  b = [0, τ, 0, ντ/g]ᵀ,
//   τ = 1/60 s, ν = 13.2 s⁻², g = 9.81 m/s², Q = diag(1.25, 1, 12, 0.25), R = 0.01,
//   μ_0 = 0, Σ_0 = diag(0.1, 0.1, 0.1, 0.1), Σ_T = 0.01 Σ_0.
#ifndef NATGRAD_MODEL_CART_POLE_H_
#define NATGRAD_MODEL_CART_POLE_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad {

inline constexpr double kCartPoleTimeStep = 1.0 / 60.0;  // τ, seconds per step (60 Hz)
inline constexpr double kCartPoleNu = 13.2;              // ν, s⁻²
inline constexpr double kGravity = 9.81;                 // g, m/s²
inline constexpr double kCartPoleDefaultGamma = 0.95;    // the γ the paper's text states
inline constexpr double kPaperSigmaMin = 0.1;            // σ = 0.1 + 1/(1 + exp(η))

// @throws std::invalid_argument if γ ∉ (0, 1].
LinearQuadraticSystem CartPole(double gamma = kCartPoleDefaultGamma);

// The same dynamics with the transition noise scaled, Σ_T = noise_scale · 0.01Σ_0 (0: the
// deterministic transitions for which LSTD-Q is exact). @throws std::invalid_argument as
// CartPole, or if noise_scale < 0.
LinearQuadraticSystem CartPoleWithNoiseScale(double gamma, double noise_scale);

// The centre of the paper's 100 initial policies, K = [10, 15, −90, −25] with η = 0
// (σ = σ_min + 0.5 = 0.6): natgrad's default cart-pole policy.
GaussianLinearPolicy CartPoleCentrePolicy();

// The acceptable region |α| ≤ π/6, |x| ≤ 1.5 m; a simulated pole leaving it is reset to a new
// start state drawn from p(x_0).
struct CartPoleAcceptableRegion {
  double max_abs_angle = 3.14159265358979323846 / 6.0;  // rad
  double max_abs_position = 1.5;                        // m
  bool Contains(const Eigen::VectorXd& x) const;
  // So that the region itself serves as a TransitionStream::Region.
  bool operator()(const Eigen::VectorXd& x) const { return Contains(x); }
};

}  // namespace natgrad

#endif  // NATGRAD_MODEL_CART_POLE_H_
