// MdpSolver in a natgrad built without PETSc: UMFPACK alone.
#include <stdexcept>

#include "mdp_solver.h"

namespace natgrad::cli {

struct MdpSolver::Session {};

MdpSolver::MdpSolver(const Arguments& arguments, const Job& job) {
  const std::string name = arguments.Text("--solver").value_or("umfpack");
  if (name == "petsc") {
    throw std::invalid_argument("--solver petsc: this natgrad was built without PETSc");
  }
  if (name != "umfpack") {
    throw std::invalid_argument("--solver: must be umfpack, got '" + name + "'");
  }
  if (arguments.Has("--petsc-options")) {
    throw std::invalid_argument("--petsc-options: applies to --solver petsc only");
  }
  if (job.size() > 1) {
    throw std::invalid_argument("--solver umfpack: runs in one process, not on " +
                                std::to_string(job.size()) + " MPI ranks");
  }
}

MdpSolver::~MdpSolver() = default;

}  // namespace natgrad::cli
