// natgrad on the ranks of an MPI job, from a project of one's own: a verdict whose batches are
// spread over the ranks and a calibration run whose repetitions are (both by MpiWorkSharing),
// and a gridworld's exact references solved by PETSc across the ranks. Run it
// with mpirun -n K. Every rank exits 0 if each distributed result is the one computed in one
// process: bit for bit for the verdicts, to 1e-10 relative for PETSc's iterative solve.
#include <mpi.h>

#include <algorithm>
#include <cstdint>
#include <iostream>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/model/gridworld.h"
#include "natgrad/mpi/mpi_work_sharing.h"
#include "natgrad/petsc/petsc_system.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/verify_unbiased.h"

namespace {

// A double integrator x' = Ax + Bu + w (0.1 s steps), episodes of N = 5, γ = 0.9.
natgrad::verify::Problem DoubleIntegrator() {
  Eigen::Matrix2d A;
  A << 1, 0.1, 0, 1;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const natgrad::LinearQuadraticSystem system(A, Eigen::Vector2d(0, 0.1), I,
                                              Eigen::MatrixXd::Constant(1, 1, 0.1), 0.001 * I,
                                              0.01 * I, Eigen::Vector2d(1, 0), 0.9);
  const natgrad::GaussianLinearPolicy policy(Eigen::RowVector2d(-1, -0.5),
                                             Eigen::VectorXd::Constant(1, -2.0), 0.1);
  return natgrad::verify::Problem::FiniteHorizonLq(system, policy, 5);
}

Eigen::VectorXd Gpomdp(const natgrad::verify::EpisodeBatch& batch) {
  return natgrad::EstimateGpomdp(batch.scored, natgrad::Baseline::kOptimal).gradient;
}

double RelativeGap(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() / b.norm();
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  bool ok = true;
  {
    const natgrad::PetscSession petsc;  // MPI was initialised first: it stays ours to finalise
    const natgrad::mpi::MpiWorkSharing sharing(MPI_COMM_WORLD);
    const natgrad::verify::Problem problem = DoubleIntegrator();

    // One verdict, its batches on the ranks.
    natgrad::verify::VerdictOptions options;
    options.relative_tolerance = 0.1;
    options.seed = 7;
    const natgrad::verify::VerdictReport alone =
        natgrad::verify::VerifyUnbiased(&Gpomdp, problem, options);
    options.work_sharing = &sharing;
    const natgrad::verify::VerdictReport spread =
        natgrad::verify::VerifyUnbiased(&Gpomdp, problem, options);
    ok = ok && spread.passed() && spread.Describe() == alone.Describe();

    // A calibration run, its repetitions (whole verdicts) on the ranks.
    const auto verdict = [&](std::uint64_t seed) {
      natgrad::verify::VerdictOptions o;
      o.relative_tolerance = 0.3;
      o.false_failure_rate = 0.1;
      o.false_pass_rate = 0.1;
      o.seed = seed;
      return natgrad::verify::VerifyUnbiased(&Gpomdp, problem, o).verdict;
    };
    const natgrad::verify::RepeatedVerdicts calibration =
        natgrad::verify::RepeatVerdict(verdict, 1, 12, &sharing);
    ok = ok && calibration.verdicts == natgrad::verify::RepeatVerdict(verdict, 1, 12).verdicts;

    // A 40 × 40 gridworld's references, by UMFPACK here and by PETSc across the ranks.
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(12);
    theta(0) = theta(3) = 1.0;  // prefer north and east
    const natgrad::FiniteMdp mdp = natgrad::Gridworld(40, 40, 0.1, 0.99);
    const natgrad::GibbsPolicy policy(1600, 4, natgrad::GridworldFeatures(40, 40), theta);
    const natgrad::reference::FiniteMdpReference umfpack(mdp, policy);
    const natgrad::reference::FiniteMdpReference distributed(
        mdp, policy, natgrad::PetscKrylovSolver(MPI_COMM_WORLD));
    const double gap = std::max(RelativeGap(distributed.V(), umfpack.V()),
                                RelativeGap(distributed.Gradient(), umfpack.Gradient()));
    ok = ok && gap <= 1e-10;

    if (rank == 0) {
      std::cout << "on " << size << " ranks:\n"
                << spread.Describe() << "\n"
                << "calibration: " << calibration.Count(natgrad::verify::Verdict::kPass)
                << " pass, " << calibration.Count(natgrad::verify::Verdict::kFail)
                << " fail of 12 (fails at alpha = 0.1: P(as many or more) = "
                << calibration.UpperTail(natgrad::verify::Verdict::kFail, 0.1) << ")\n"
                << "gridworld of 1600 states: J = " << distributed.J()
                << ", PETSc vs UMFPACK relative gap " << gap << "\n"
                << (ok ? "every distributed result is the single process's\n"
                       : "a distributed result differs from the single process's\n");
    }
  }
  MPI_Finalize();
  return ok ? 0 : 1;
}
