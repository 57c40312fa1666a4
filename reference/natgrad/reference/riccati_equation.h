// The discounted discrete algebraic Riccati equation of the LQ system with cost xᵀQx + uᵀRu:
//
//   P = Q + γAᵀPA − γ²AᵀPB(R + γBᵀPB)⁻¹BᵀPA,   K* = −γ(R + γBᵀPB)⁻¹BᵀPA  (u = K*x),
//
// i.e. the undiscounted equation for (√γA, √γB). Solved by the generalised Schur method
// (Pappas, Laub & Sandell 1980; Van Dooren 1981): LAPACK's dgges orders the stable deflating
// subspace [U₁; U₂] of the pencil M − λL, M = [Â 0; −Q I], L = [I G; 0 Âᵀ], G = B̂R⁻¹B̂ᵀ,
// and P = U₂U₁⁻¹. Scale-invariant: the costs are balanced first (Q/α and αG of equal norm, α a
// power of two, since P(Q/α, R/α) = P/α) and the pencil by LAPACK's dggbal (diagonal row and
// column scalings, which handle states and inputs of very different scales). Newton (Hewer)
// steps, each a Stein solve for the closed loop of the current gain, then polish P to
// round-off. Where the pencil fails at extreme scales (A × 1e-150, R × 1e±150, γ = 5e-324),
// Newton's method runs from a stabilising gain instead (zero if √γA is stable, else the
// optimal gain for unit costs), which converges from any such gain. O(n³) a step; A need not
// be invertible.
#ifndef NATGRAD_REFERENCE_RICCATI_EQUATION_H_
#define NATGRAD_REFERENCE_RICCATI_EQUATION_H_

#include <Eigen/Core>

#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad::reference {

// A solution is returned only if its relative residual ‖Ric(P) − P‖_F/‖P‖_F is at most this:
// an answer less accurate than that is refused, not reported.
inline constexpr double kMaxRelativeResidual = 1e-8;

struct RiccatiSolution {
  Eigen::MatrixXd P;          // value matrix of K*: V*(x) = xᵀPx + const
  Eigen::MatrixXd K;          // optimal gain K* (m×n)
  double closed_loop_radius;  // √γ·ρ(A + BK*) < 1
  double relative_residual;   // ‖P − Ric(P)‖_F / ‖P‖_F
};

// @throws std::invalid_argument if neither route finds a solution of relative residual at most
//   kMaxRelativeResidual: with the pencil's reason where it had one (fewer than n stable
//   eigenvalues, e.g. an unstabilisable mode: the message gives the count; U₁ singular), else
//   the best residual.
RiccatiSolution SolveDiscountedRiccati(const LinearQuadraticSystem& system);

// Ric(P) − P for the discounted equation above (zero at the solution).
Eigen::MatrixXd DiscountedRiccatiResidual(const LinearQuadraticSystem& system,
                                          const Eigen::MatrixXd& P);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_RICCATI_EQUATION_H_
