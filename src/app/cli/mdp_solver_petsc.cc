// MdpSolver's PETSc start in a natgrad built with PETSc.
#include "mdp_solver.h"
#include "natgrad/petsc/petsc_system.h"

namespace natgrad::app::cli {

struct MdpSolver::Session {
  PetscSession petsc;
};

void MdpSolver::EndSession::operator()(Session* session) const { delete session; }

void MdpSolver::StartPetsc(const std::string& petsc_options) {
  session_.reset(new Session);
  PetscSolverOptions options;
  options.petsc_options = petsc_options;
  factory_ = PetscKrylovSolver(MPI_COMM_WORLD, options);
}

}  // namespace natgrad::app::cli
