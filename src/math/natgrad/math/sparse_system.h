// A solver of one sparse square system M x = b and its transpose Mᵀ y = b, chosen at run time:
// UMFPACK's LU (sparse_lu.h, the default) or, in the optional component natgrad::petsc, a
// Krylov solve preconditioned by algebraic multigrid, distributed over MPI ranks
// (natgrad/petsc/petsc_system.h). The finite-MDP references take a factory of them.
#ifndef NATGRAD_MATH_SPARSE_SYSTEM_H_
#define NATGRAD_MATH_SPARSE_SYSTEM_H_

#include <functional>
#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace natgrad {

class SparseSystem {
 public:
  virtual ~SparseSystem() = default;
  [[nodiscard]] virtual Eigen::VectorXd Solve(const Eigen::VectorXd& b) const = 0;  // M⁻¹ b
  [[nodiscard]] virtual Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& b) const = 0;
};

// Prepares the solves of M (factorises, or sets up a preconditioner); `what` names M in errors.
using SparseSystemFactory =
    std::function<std::unique_ptr<SparseSystem>(Eigen::SparseMatrix<double> M, std::string what)>;

// UMFPACK's LU (SparseLu): exact to rounding, the default.
[[nodiscard]] std::unique_ptr<SparseSystem> FactoriseByUmfpack(Eigen::SparseMatrix<double> M,
                                                               std::string what);

}  // namespace natgrad

#endif  // NATGRAD_MATH_SPARSE_SYSTEM_H_
