// The discounted discrete algebraic Riccati equation of the LQ system with cost xᵀQx + uᵀRu:
//
//   P = Q + γAᵀPA − γ²AᵀPB(R + γBᵀPB)⁻¹BᵀPA,   K* = −γ(R + γBᵀPB)⁻¹BᵀPA  (u = K*x),
//
// i.e. the undiscounted equation for (√γA, √γB). Solved by the generalised Schur method
// (Pappas, Laub & Sandell 1980; Van Dooren 1981): LAPACK's dgges orders the stable deflating
// subspace [U₁; U₂] of the pencil M − λL, M = [Â 0; −Q I], L = [I G; 0 Âᵀ], G = B̂R⁻¹B̂ᵀ,
// and P = U₂U₁⁻¹. One Hewer (Newton–Kleinman) step, a Stein solve for the closed loop of K*,
// then polishes P to round-off. O(n³); A need not be invertible.
#ifndef NATGRAD_REFERENCE_RICCATI_EQUATION_H_
#define NATGRAD_REFERENCE_RICCATI_EQUATION_H_

#include <Eigen/Core>

#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad::reference {

struct RiccatiSolution {
  Eigen::MatrixXd P;               // value matrix of K*: V*(x) = xᵀPx + const
  Eigen::MatrixXd K;               // optimal gain K* (m×n)
  double closed_loop_radius;       // √γ·ρ(A + BK*) < 1
  double relative_residual;        // ‖P − Ric(P)‖_F / ‖P‖_F
};

// @throws std::invalid_argument if (√γA, √γB) has no stabilising solution (the pencil
//   does not have n stable eigenvalues, e.g. an unstabilisable mode: the message gives the
//   count), or the stable subspace is not a graph (U₁ singular).
RiccatiSolution SolveDiscountedRiccati(const LinearQuadraticSystem& system);

// Ric(P) − P for the discounted equation above (zero at the solution).
Eigen::MatrixXd DiscountedRiccatiResidual(const LinearQuadraticSystem& system,
                                          const Eigen::MatrixXd& P);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_RICCATI_EQUATION_H_
