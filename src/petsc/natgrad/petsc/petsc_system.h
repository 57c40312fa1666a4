// Sparse solves by PETSc (the optional component natgrad::petsc, built when PETSc and MPI are
// found): M x = b by GMRES and Mᵀ y = b by BiCGStab (on Mᵀ assembled), each right-preconditioned
// by hypre's BoomerAMG algebraic multigrid, distributed over the ranks of an MPI communicator.
// Where UMFPACK's LU of a 2-D grid needs n^{3/2} flops and memory to match, multigrid needs O(n)
// per iteration and a number of iterations that hardly grows with n (docs/distributed.md measures
// both on the gridworld).
//
// Every rank passes the same M and b and receives the whole solution; each owns a contiguous
// block of rows (PETSc's default split) and the solves exchange only the blocks' borders.
// Accuracy: the iteration stops at the true (unpreconditioned) residual ‖b − Mx‖ ≤
// relative_tolerance·‖b‖; the error is at most κ(M) times that (κ ≤ (1 + γ)/(1 − γ) in the ∞-norm
// for M = I − γP_π), which is why the default asks 1e-13 for references that must agree with
// UMFPACK's to 1e-10.
#ifndef NATGRAD_PETSC_PETSC_SYSTEM_H_
#define NATGRAD_PETSC_PETSC_SYSTEM_H_

#include <mpi.h>

#include <string>

#include "natgrad/math/sparse_system.h"

namespace natgrad {

struct PetscSolverOptions {
  double relative_tolerance = 1e-13;  // of the true residual, relative to ‖b‖
  int max_iterations = 2000;
  // Entries for PETSc's options database, e.g. "-ksp_type bcgs" or, for a distributed direct
  // solve, "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps". They override
  // the defaults above (every rank must give the same).
  std::string petsc_options;

  // @throws std::invalid_argument naming the field and the rule.
  void Validate() const;
};

// PETSc for its lifetime (and MPI with it, if nobody initialised MPI before). Collective.
// PETSc's printing (-help, -ksp_view, -log_view) goes to standard error, and its errors come
// back as exceptions carrying its message (no traceback).
class PetscSession {
 public:
  PetscSession();
  ~PetscSession();
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  bool initialised_here_ = false;
};

// The factory of PETSc solvers on `communicator`, for FiniteMdpReference and the like; every rank
// calls it together, with the same M. A PetscSession must live while its systems do.
// @throws std::invalid_argument for invalid options. The systems it makes throw
//   std::invalid_argument where PETSc refuses the options database's entries (an unknown
//   -ksp_type) or a solve does not converge within them, std::runtime_error for PETSc's other
//   failures.
[[nodiscard]] SparseSystemFactory PetscKrylovSolver(MPI_Comm communicator,
                                                    PetscSolverOptions options = {});

}  // namespace natgrad

#endif  // NATGRAD_PETSC_PETSC_SYSTEM_H_
