// The discrete Lyapunov (Stein) equation X = F X Fᵀ + C, solved by the Schur method
// (Barraud 1977; the discrete analogue of Bartels–Stewart): F = U T Uᵀ with Eigen's real
// Schur form, then Y = UᵀXU solved block by block from the bottom right of the
// quasi-triangular T, O(n³) in all. For X = FᵀXF + C pass Fᵀ.
#ifndef NATGRAD_MATH_STEIN_EQUATION_H_
#define NATGRAD_MATH_STEIN_EQUATION_H_

#include <Eigen/Core>

namespace natgrad {

struct SteinSolution {
  Eigen::MatrixXd X;         // symmetric
  double spectral_radius;    // ρ(F)
  double relative_residual;  // ‖X − FXFᵀ − C‖_F / max(‖X‖_F, ‖C‖_F)
};

// @throws std::invalid_argument if F is not square, C not of F's size or not symmetric, an
//   entry is not finite, or ρ(F) ≥ 1 (then no solution is the convergent series
//   Σ_t F^t C (Fᵀ)^t; the message gives ρ(F)).
SteinSolution SolveStein(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C);

// Spectral radius ρ(F) = max |λ_i(F)|.
double SpectralRadius(const Eigen::MatrixXd& F);

}  // namespace natgrad

#endif  // NATGRAD_MATH_STEIN_EQUATION_H_
