#include "natgrad/petsc/petsc_system.h"

#include <petscksp.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

// PETSc's own words for its latest error (its handler is set to return codes, not to print).
std::string PetscMessage(PetscErrorCode code) {
  const char* generic = nullptr;
  char* specific = nullptr;
  PetscErrorMessage(static_cast<int>(code), &generic, &specific);
  std::string message = "error " + std::to_string(static_cast<int>(code));
  if (generic) message += ", " + std::string(generic);
  if (specific && *specific) message += ": " + std::string(specific);
  return message;
}

void Check(PetscErrorCode code, const char* call) {
  if (code != 0) {
    throw std::runtime_error(std::string("PETSc: ") + call + " failed (" + PetscMessage(code) +
                             ")");
  }
}

// The calls that read the options database: their failures (an unknown -ksp_type, a bad value)
// are the options' fault, and refused as bad input.
void CheckOptions(PetscErrorCode code, const char* call) {
  if (code != 0) {
    throw std::invalid_argument(std::string("PETSc options: ") + call + " failed (" +
                                PetscMessage(code) + ")");
  }
}

class StdoutToStderr {
 public:
  StdoutToStderr() : saved_(stdout) { stdout = stderr; }
  ~StdoutToStderr() { stdout = saved_; }
  StdoutToStderr(const StdoutToStderr&) = delete;
  StdoutToStderr& operator=(const StdoutToStderr&) = delete;

 private:
  FILE* saved_;
};

// One KSP on one assembled matrix: M or Mᵀ, each with a multigrid set-up of its own (BoomerAMG's
// transposed V-cycle, which one set-up would serve, breaks down with its default smoothers).
// `prefix` names its entries in PETSc's options database ("", "transposed_").
class KrylovSolve {
 public:
  // `csr`: the whole matrix row by row (every rank has it); rows [first, first + local) are ours.
  KrylovSolve(const Eigen::SparseMatrix<double, Eigen::RowMajor>& csr, PetscInt first,
              PetscInt local, MPI_Comm comm, const PetscSolverOptions& o, const char* prefix) {
    // The set-up prints what -help asks, some of it (the lists of types) to C's stdout
    // whatever PETSC_STDOUT says: stdout points at stderr meanwhile, so that natgrad's result
    // (written later, through std::cout) is alone on standard output.
    const StdoutToStderr help_to_stderr;
    try {
      Create(csr, first, local, comm, o, prefix);
    } catch (...) {
      Destroy();  // what was created before the failure (PETSc's destroys take null handles)
      throw;
    }
  }
  ~KrylovSolve() { Destroy(); }
  KrylovSolve(const KrylovSolve&) = delete;
  KrylovSolve& operator=(const KrylovSolve&) = delete;

  Eigen::VectorXd Solve(const Eigen::VectorXd& b, PetscInt first, const std::string& what) const;

 private:
  void Create(const Eigen::SparseMatrix<double, Eigen::RowMajor>& csr, PetscInt first,
              PetscInt local, MPI_Comm comm, const PetscSolverOptions& o, const char* prefix) {
    const PetscInt n = static_cast<PetscInt>(csr.rows());
    const int* outer = csr.outerIndexPtr();
    std::vector<PetscInt> rows(static_cast<std::size_t>(local) + 1);
    for (PetscInt k = 0; k <= local; ++k) rows[k] = outer[first + k] - outer[first];
    Check(MatCreateMPIAIJWithArrays(comm, local, local, n, n, rows.data(),
                                    csr.innerIndexPtr() + outer[first],
                                    csr.valuePtr() + outer[first], &matrix_),
          "MatCreateMPIAIJWithArrays");
    Check(KSPCreate(comm, &ksp_), "KSPCreate");
    Check(KSPSetOptionsPrefix(ksp_, prefix), "KSPSetOptionsPrefix");
    Check(KSPSetOperators(ksp_, matrix_, matrix_), "KSPSetOperators");
    Check(KSPSetType(ksp_, KSPGMRES), "KSPSetType");
    Check(KSPGMRESSetRestart(ksp_, 100), "KSPGMRESSetRestart");
    Check(KSPSetPCSide(ksp_, PC_RIGHT), "KSPSetPCSide");
    Check(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    Check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
    Check(KSPSetTolerances(ksp_, o.relative_tolerance, 0.0, PETSC_DEFAULT, o.max_iterations),
          "KSPSetTolerances");
    PC pc;
    Check(KSPGetPC(ksp_, &pc), "KSPGetPC");
    Check(PCSetType(pc, PCHYPRE), "PCSetType");
    Check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType");
    CheckOptions(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
    CheckOptions(KSPSetUp(ksp_), "KSPSetUp");
    Check(MatCreateVecs(matrix_, &x_, &b_), "MatCreateVecs");
    Check(VecScatterCreateToAll(x_, &to_all_, &all_), "VecScatterCreateToAll");
  }
  void Destroy() {
    VecScatterDestroy(&to_all_);
    VecDestroy(&all_);
    VecDestroy(&x_);
    VecDestroy(&b_);
    KSPDestroy(&ksp_);
    MatDestroy(&matrix_);
  }

  Mat matrix_ = nullptr;
  KSP ksp_ = nullptr;
  Vec x_ = nullptr, b_ = nullptr, all_ = nullptr;
  VecScatter to_all_ = nullptr;
};

Eigen::VectorXd KrylovSolve::Solve(const Eigen::VectorXd& b, PetscInt first,
                                   const std::string& what) const {
  PetscScalar* mine = nullptr;
  PetscInt local = 0;
  Check(VecGetLocalSize(b_, &local), "VecGetLocalSize");
  Check(VecGetArray(b_, &mine), "VecGetArray");
  for (PetscInt k = 0; k < local; ++k) mine[k] = b(first + k);
  Check(VecRestoreArray(b_, &mine), "VecRestoreArray");
  // x₀ = b: the first residual b − Mb is then spread over b's neighbours. From x₀ = 0 a unit
  // vector b (the occupancy's p₀ = e_r) is BiCGStab's shadow residual too, and r̂₀ᵀr_k can
  // vanish before convergence (a breakdown at 1e-11 of ‖b‖ on the gridworlds).
  Check(VecCopy(b_, x_), "VecCopy");
  Check(KSPSolve(ksp_, b_, x_), "KSPSolve");
  KSPConvergedReason reason;
  Check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  if (reason < 0) {
    PetscInt iterations = 0;
    PetscReal residual = 0.0;
    KSPGetIterationNumber(ksp_, &iterations);
    KSPGetResidualNorm(ksp_, &residual);
    // The options (tolerance, iterations, method) ask what this system does not give.
    throw std::invalid_argument("PETSc solve of " + what + " did not converge (" +
                                KSPConvergedReasons[reason] + " after " +
                                std::to_string(iterations) + " iterations, residual " +
                                FormatNumber(residual / b.norm()) + " of ‖b‖)");
  }
  Check(VecScatterBegin(to_all_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
  Check(VecScatterEnd(to_all_, x_, all_, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
  const PetscScalar* whole = nullptr;
  Check(VecGetArrayRead(all_, &whole), "VecGetArrayRead");
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(whole, b.size());
  Check(VecRestoreArrayRead(all_, &whole), "VecRestoreArrayRead");
  return x;
}

class PetscKrylovSystem final : public SparseSystem {
 public:
  PetscKrylovSystem(const Eigen::SparseMatrix<double>& M, std::string what, MPI_Comm comm,
                    const PetscSolverOptions& o)
      : what_(std::move(what)), n_(M.rows()) {
    if (M.rows() != M.cols()) {
      throw std::invalid_argument("PETSc solve of " + what_ + ": the matrix is " +
                                  std::to_string(M.rows()) + " × " + std::to_string(M.cols()) +
                                  ", not square");
    }
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    const PetscInt n = static_cast<PetscInt>(M.rows());
    PetscInt local = PETSC_DECIDE, global = n;
    Check(PetscSplitOwnership(comm, &local, &global), "PetscSplitOwnership");
    PetscInt end = 0;
    MPI_Scan(&local, &end, 1, MPIU_INT, MPI_SUM, comm);
    first_ = end - local;
    // A column-major M is Mᵀ row by row; a row-major copy is M row by row.
    const Eigen::SparseMatrix<double, Eigen::RowMajor> rows = M;
    forward_ = std::make_unique<KrylovSolve>(rows, first_, local, comm, o, "");
    const Eigen::SparseMatrix<double, Eigen::RowMajor> transposed = M.transpose();
    backward_ = std::make_unique<KrylovSolve>(transposed, first_, local, comm, o, "transposed_");
  }

  Eigen::VectorXd Solve(const Eigen::VectorXd& b) const override {
    return forward_->Solve(RequireSize(b), first_, what_);
  }
  Eigen::VectorXd SolveTransposed(const Eigen::VectorXd& b) const override {
    return backward_->Solve(RequireSize(b), first_, what_ + " (transposed)");
  }

 private:
  const Eigen::VectorXd& RequireSize(const Eigen::VectorXd& b) const {
    if (b.size() != n_) {
      throw std::invalid_argument("PETSc solve of " + what_ + ": the right-hand side has " +
                                  std::to_string(b.size()) + " entries, the matrix " +
                                  std::to_string(n_) + " rows");
    }
    return b;
  }

  std::string what_;
  Eigen::Index n_;
  PetscInt first_ = 0;
  std::unique_ptr<KrylovSolve> forward_, backward_;
};

// The defaults measured fastest on the 10⁶-state gridworld (docs/distributed.md). Both systems:
// BoomerAMG with HMIS coarsening and extended+i interpolation of at most 4 entries a row. M:
// one level of aggressive coarsening (a V-cycle of 83 ms against 250 ms with hypre's defaults,
// for 20 GMRES iterations instead of 13). Mᵀ (which is not row-diagonally dominant: a state's
// in-flow may exceed 1): BiCGStab (30 iterations where GMRES(100) needed 104), smoothed by two
// forward Gauss–Seidel sweeps, without aggressive coarsening (with it, BiCGStab diverged on
// 2 ranks): 14–18 iterations on 1–3 ranks. Entries already in the options database
// (PETSC_OPTIONS, the caller's petsc_options) win.
void SetDefault(const std::string& name, const char* value) {
  PetscBool set = PETSC_FALSE;
  Check(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set), "PetscOptionsHasName");
  if (!set) Check(PetscOptionsSetValue(nullptr, name.c_str(), value), "PetscOptionsSetValue");
}

// PETSc's help lines (-help), on the communicator's first rank, to standard error.
PetscErrorCode HelpToStandardError(MPI_Comm comm, const char format[], ...) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank != 0) return 0;
  va_list arguments;
  va_start(arguments, format);
  std::vfprintf(stderr, format, arguments);
  va_end(arguments);
  return 0;
}

void SetDefaultOptions() {
  for (const std::string prefix : {"-", "-transposed_"}) {
    SetDefault(prefix + "pc_hypre_boomeramg_coarsen_type", "HMIS");
    SetDefault(prefix + "pc_hypre_boomeramg_interp_type", "ext+i");
    SetDefault(prefix + "pc_hypre_boomeramg_P_max", "4");
  }
  SetDefault("-pc_hypre_boomeramg_agg_nl", "1");
  SetDefault("-transposed_ksp_type", "bcgs");
  SetDefault("-transposed_pc_hypre_boomeramg_relax_type_all", "SOR/Jacobi");
  SetDefault("-transposed_pc_hypre_boomeramg_grid_sweeps_all", "2");
}

}  // namespace

void PetscSolverOptions::Validate() const {
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0)) {
    throw std::invalid_argument("relative_tolerance: must lie in (0, 1), got " +
                                FormatNumber(relative_tolerance));
  }
  if (max_iterations < 1) {
    throw std::invalid_argument("max_iterations: must be >= 1, got " +
                                std::to_string(max_iterations));
  }
}

PetscSession::PetscSession() {
  PetscBool initialised = PETSC_FALSE;
  Check(PetscInitialized(&initialised), "PetscInitialized");
  if (initialised) return;
  // natgrad reports its own faults (natgrad/mpi/mpi_work_sharing.h); PETSc's handler
  // would take SIGSEGV and friends first.
  Check(PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr), "PetscOptionsSetValue");
  Check(PetscInitializeNoArguments(), "PetscInitialize");
  initialised_here_ = true;
  // natgrad's standard output is its result (JSON, say): PETSc's (-help, -ksp_view,
  // -log_view) goes to standard error. (PetscInitialize sets PETSC_STDOUT to stdout.)
  PETSC_STDOUT = stderr;
  PetscHelpPrintf = &HelpToStandardError;
  // Errors become codes that Check turns into exceptions with PETSc's message, instead of
  // tracebacks printed by every rank.
  Check(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), "PetscPushErrorHandler");
}

PetscSession::~PetscSession() {
  if (initialised_here_) PetscFinalize();
}

SparseSystemFactory PetscKrylovSolver(MPI_Comm communicator, PetscSolverOptions options) {
  options.Validate();
  if (!options.petsc_options.empty()) {
    Check(PetscOptionsInsertString(nullptr, options.petsc_options.c_str()),
          "PetscOptionsInsertString");
  }
  SetDefaultOptions();
  return [communicator, options](Eigen::SparseMatrix<double> M,
                                 std::string what) -> std::unique_ptr<SparseSystem> {
    M.makeCompressed();
    return std::make_unique<PetscKrylovSystem>(M, std::move(what), communicator, options);
  };
}

}  // namespace natgrad
