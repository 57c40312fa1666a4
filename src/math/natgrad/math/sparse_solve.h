// The sparse counterpart of RegularisedSolve, for critics with many sparse features (for
// instance tile or one-hot state features): the symmetric positive semi-definite normal
// equations A x = b (A = Σ φ̂φ̂ᵀ, as eNAC accumulates) are factorised by SuiteSparse's CHOLMOD
// through Eigen's CholmodSupport. If the factorisation fails because A is only semi-definite,
// λI with λ = 1e-10·max_i A_ii is added and the solve retried (then ×10, up to 1e-4·max A_ii);
// λ is reported. The condition number of the factorised matrix is estimated by 30 steps of
// power iteration on it and of inverse iteration through the factor.
#ifndef NATGRAD_MATH_SPARSE_SOLVE_H_
#define NATGRAD_MATH_SPARSE_SOLVE_H_

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "natgrad/math/regularised_solve.h"

namespace natgrad {

// @throws std::invalid_argument if A is not square of b's size, has non-finite entries, or
//   cannot be factorised even with the largest λ.
RegularisedSolution SparseRegularisedSolve(const Eigen::SparseMatrix<double>& A,
                                           const Eigen::VectorXd& b);

}  // namespace natgrad

#endif  // NATGRAD_MATH_SPARSE_SOLVE_H_
