// MdpSolver in a natgrad built with PETSc.
#include <stdexcept>

#include "mdp_solver.h"
#include "natgrad/petsc/petsc_system.h"

namespace natgrad::cli {

struct MdpSolver::Session {
  PetscSession petsc;
};

MdpSolver::MdpSolver(const Arguments& arguments, const Job& job) {
  const std::string name = arguments.Text("--solver").value_or("umfpack");
  if (name != "umfpack" && name != "petsc") {
    throw std::invalid_argument("--solver: must be umfpack or petsc, got '" + name + "'");
  }
  if (name != "petsc" && arguments.Has("--petsc-options")) {
    throw std::invalid_argument("--petsc-options: applies to --solver petsc only");
  }
  if (name == "umfpack") {
    if (job.size() > 1) {
      throw std::invalid_argument("--solver umfpack: runs in one process, not on " +
                                  std::to_string(job.size()) + " MPI ranks (use --solver petsc)");
    }
    return;
  }
  session_ = std::make_unique<Session>();
  PetscSolverOptions options;
  options.petsc_options = arguments.Text("--petsc-options").value_or("");
  factory_ = PetscKrylovSolver(MPI_COMM_WORLD, options);
}

MdpSolver::~MdpSolver() = default;

}  // namespace natgrad::cli
