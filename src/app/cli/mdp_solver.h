// The sparse solver that `--solver` names for the finite-MDP references: umfpack (UMFPACK's LU,
// the default, one process) or petsc (GMRES with hypre's BoomerAMG on the job's MPI ranks,
// when natgrad was built with PETSc; `--petsc-options` passes entries to PETSc's options
// database). It keeps PETSc initialised while it lives.
#ifndef NATGRAD_APP_CLI_MDP_SOLVER_H_
#define NATGRAD_APP_CLI_MDP_SOLVER_H_

#include <memory>
#include <string>

#include "arguments.h"
#include "job.h"
#include "natgrad/math/sparse_system.h"

namespace natgrad::app::cli {

class MdpSolver {
 public:
  // @throws std::invalid_argument for an unknown --solver, petsc in a build without PETSc,
  //   --petsc-options without petsc, or umfpack on more than one rank.
  MdpSolver(const Arguments& arguments, const Job& job);
  MdpSolver(const MdpSolver&) = delete;
  MdpSolver& operator=(const MdpSolver&) = delete;

  const SparseSystemFactory& factory() const { return factory_; }

 private:
  struct Session;
  struct EndSession {  // defined beside Session, in the build's file
    void operator()(Session* session) const;
  };
  // Initialises PETSc and sets factory_ (mdp_solver_petsc.cc), or refuses in a build without
  // PETSc (mdp_solver_umfpack.cc).
  void StartPetsc(const std::string& petsc_options);

  std::unique_ptr<Session, EndSession> session_;
  SparseSystemFactory factory_ = FactoriseByUmfpack;
};

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_MDP_SOLVER_H_
