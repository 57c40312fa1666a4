// MdpSolver's PETSc start in a natgrad built without PETSc: refused.
#include <stdexcept>

#include "mdp_solver.h"

namespace natgrad::app::cli {

struct MdpSolver::Session {};

void MdpSolver::EndSession::operator()(Session* session) const { delete session; }

void MdpSolver::StartPetsc(const std::string&) {
  throw std::invalid_argument("--solver petsc: this natgrad was built without PETSc");
}

}  // namespace natgrad::app::cli
