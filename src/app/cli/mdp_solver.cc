#include "mdp_solver.h"

#include <stdexcept>

namespace natgrad::app::cli {

MdpSolver::MdpSolver(const Arguments& arguments, const Job& job) {
  const std::string name = arguments.Text("--solver").value_or("umfpack");
  if (name != "umfpack" && name != "petsc") {
    throw std::invalid_argument("--solver: must be umfpack or petsc, got '" + name + "'");
  }
  if (name != "petsc" && arguments.Has("--petsc-options")) {
    throw std::invalid_argument("--petsc-options: applies to --solver petsc only");
  }
  if (name == "petsc") {
    StartPetsc(arguments.Text("--petsc-options").value_or(""));
  } else {
    job.RequireOneProcess("--solver umfpack", "use --solver petsc");
  }
}

}  // namespace natgrad::app::cli
