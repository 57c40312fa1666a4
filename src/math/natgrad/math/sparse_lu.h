// One sparse LU factorisation of a square matrix M by SuiteSparse UMFPACK, solving both
// M x = b and Mᵀ y = b with it. Eigen's UmfPackLU wrapper has no transposed solve, so the finite-
// MDP reference had to factorise I − γP_π twice (for V and for the occupancy); UMFPACK's own
// UMFPACK_At solve reuses the one factorisation, which dominates the cost at scale
// (docs/benchmarks.md). It calls UMFPACK's 64-bit interface (umfpack_dl_*) at every size: the
// 32-bit one (umfpack_di_*) counts its workspace in int and reported out of memory at 4·10⁶
// gridworld states with 15 GB free, where the 64-bit one factorises in 10.7 GB. The results
// agree to round-off (bit for bit on the gridworld references of 900 and 9·10⁴ states).
#ifndef NATGRAD_MATH_SPARSE_LU_H_
#define NATGRAD_MATH_SPARSE_LU_H_

#include <cstdint>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "natgrad/math/sparse_system.h"

namespace natgrad {

class SparseLu final : public SparseSystem {
 public:
  // Factorises M (copied: UMFPACK's solves read M again for iterative refinement).
  // @throws std::invalid_argument naming `what` and UMFPACK's status if M is not square or is
  //   numerically singular, std::bad_alloc if UMFPACK runs out of memory.
  SparseLu(Eigen::SparseMatrix<double> M, std::string what);

  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const override;            // M⁻¹ b
  Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& b) const override;  // M⁻ᵀ b

 private:
  struct NumericDeleter {
    void operator()(void* numeric) const;
  };
  Eigen::VectorXd SolveSystem(int system, const Eigen::VectorXd& b) const;

  Eigen::SparseMatrix<double, Eigen::ColMajor, std::int64_t> M_;  // SuiteSparse_long indices
  std::string what_;
  std::unique_ptr<void, NumericDeleter> numeric_;
};

}  // namespace natgrad

#endif  // NATGRAD_MATH_SPARSE_LU_H_
