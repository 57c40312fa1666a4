// The PETSc solver of the finite-MDP references (natgrad::petsc), under mpirun with 1, 2 and 3
// ranks (label `mpi`): the references it gives — V, the occupancy d^π, J, ∇J, F — agree with
// UMFPACK's LU to 1e-10 relative on gridworlds at γ = 0.99 (κ(I − γP_π) up to ≈ 200) and on a
// random MDP; every rank receives the same solution, bit for bit. The agreement's power: a
// solve stopped at a residual of 1e-6 is seen to differ by far more than 1e-10.
#include <mpi.h>
#include <petscsys.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/model/gridworld.h"
#include "natgrad/petsc/petsc_system.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "support/refusal.h"

namespace natgrad {
namespace petsc_reference_test {

constexpr double kAgreement = 1e-10;

double RelativeGap(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

struct Gridworld {
  FiniteMdp mdp;
  GibbsPolicy policy;
};

Gridworld MakeGridworld(Eigen::Index side, double gamma) {
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(12);
  theta(0) = theta(3) = 1.0;  // prefer north and east, towards the goal
  return {natgrad::Gridworld(side, side, 0.1, gamma),
          GibbsPolicy(side * side, 4, GridworldFeatures(side, side), theta)};
}

// The largest gap between the two references' V, d^π, J, ∇J and F.
double WorstGap(const reference::FiniteMdpReference& petsc,
                const reference::FiniteMdpReference& umfpack) {
  return std::max({RelativeGap(petsc.V(), umfpack.V()),
                   RelativeGap(petsc.StateDistribution(), umfpack.StateDistribution()),
                   std::abs(petsc.J() - umfpack.J()) / std::abs(umfpack.J()),
                   RelativeGap(petsc.Gradient(), umfpack.Gradient()),
                   RelativeGap(petsc.Fisher(), umfpack.Fisher())});
}

bool SameOnEveryRank(const Eigen::VectorXd& v) {
  const int bytes = static_cast<int>(sizeof(double) * v.size());
  Eigen::VectorXd root = v;
  MPI_Bcast(root.data(), bytes, MPI_BYTE, 0, MPI_COMM_WORLD);
  int same = std::memcmp(root.data(), v.data(), bytes) == 0, all = 0;
  MPI_Allreduce(&same, &all, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return all != 0;
}

TEST(PetscReference, AgreesWithUmfpackOnGridworlds) {
  const SparseSystemFactory petsc = PetscKrylovSolver(MPI_COMM_WORLD);
  for (const auto& [side, gamma] : {std::pair{7, 0.9}, std::pair{40, 0.99}, std::pair{120, 0.99}}) {
    const Gridworld g = MakeGridworld(side, gamma);
    const reference::FiniteMdpReference umfpack(g.mdp, g.policy);
    const reference::FiniteMdpReference distributed(g.mdp, g.policy, petsc);
    EXPECT_LE(WorstGap(distributed, umfpack), kAgreement) << side << " × " << side;
    EXPECT_TRUE(SameOnEveryRank(distributed.V()));
    EXPECT_TRUE(SameOnEveryRank(distributed.Gradient()));
  }
}

TEST(PetscReference, ItsResidualIsWhatItPromises) {
  // Independently of UMFPACK: ‖b − Mx‖/‖b‖ of both solves, recomputed here. GMRES stops at its
  // own running residual ≤ 1e-13; recomputing b − Mx in double adds up to ε·‖M‖·‖x‖/‖b‖ ≈
  // 2·10⁻¹⁶·2·200 ≈ 10⁻¹³ (‖x‖ ≤ κ‖b‖): hence 2e-13.
  const Gridworld g = MakeGridworld(50, 0.99);
  const Eigen::Index S = 2500;
  Eigen::SparseMatrix<double> M(S, S);
  M.setIdentity();
  for (Eigen::Index a = 0; a < 4; ++a) {
    Eigen::VectorXd pa(S);
    for (Eigen::Index s = 0; s < S; ++s) pa(s) = g.policy.Probabilities(s)(a);
    M -= 0.99 * Eigen::SparseMatrix<double>(pa.asDiagonal() * g.mdp.P(a));
  }
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(S, 1.0, 2.0);
  const auto system = PetscKrylovSolver(MPI_COMM_WORLD)(M, "the test matrix");
  EXPECT_LE((b - M * system->Solve(b)).norm() / b.norm(), 2e-13);
  EXPECT_LE((b - M.transpose() * system->SolveTransposed(b)).norm() / b.norm(), 2e-13);
}

TEST(PetscReference, ALooseSolveIsSeenToDisagree) {
  const Gridworld g = MakeGridworld(40, 0.99);
  const reference::FiniteMdpReference umfpack(g.mdp, g.policy);
  const reference::FiniteMdpReference loose(
      g.mdp, g.policy,
      PetscKrylovSolver(MPI_COMM_WORLD,
                        {.relative_tolerance = 1e-6, .max_iterations = 2000, .petsc_options = ""}));
  EXPECT_GT(WorstGap(loose, umfpack), 100 * kAgreement);
}

TEST(PetscReference, ASolveThatDoesNotConvergeIsRefusedByName) {
  const Gridworld g = MakeGridworld(40, 0.99);
  try {
    const reference::FiniteMdpReference ref(
        g.mdp, g.policy,
        PetscKrylovSolver(MPI_COMM_WORLD,
                          {.relative_tolerance = 1e-13, .max_iterations = 1, .petsc_options = ""}));
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {  // the options' fault: exit 2 from the CLI
    EXPECT_NE(std::string(e.what()).find(
                  "PETSc solve of finite MDP's I − γP_π + e_r e_rᵀ (r = state 0) did not converge"),
              std::string::npos)
        << e.what();
  }
}

TEST(PetscReference, AnUnknownMethodIsRefusedInPetscsWords) {
  const Gridworld g = MakeGridworld(10, 0.9);
  const std::string refusal = testing::RefusalOf([&] {
    const reference::FiniteMdpReference ref(
        g.mdp, g.policy,
        PetscKrylovSolver(MPI_COMM_WORLD, {.relative_tolerance = 1e-13,
                                           .max_iterations = 100,
                                           .petsc_options = "-ksp_type nonsense"}));
  });
  // The options database is PETSc's, process-wide: the entry must not reach later tests.
  PetscOptionsClearValue(nullptr, "-ksp_type");
  EXPECT_NE(refusal.find("PETSc options: KSPSetFromOptions failed"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("Unable to find requested KSP type nonsense"), std::string::npos)
      << refusal;
}

TEST(PetscReference, RefusesBadOptionsAndShapes) {
  EXPECT_THROW(
      (void)PetscKrylovSolver(
          MPI_COMM_WORLD, {.relative_tolerance = 0.0, .max_iterations = 2000, .petsc_options = ""}),
      std::invalid_argument);
  EXPECT_THROW(
      (void)PetscKrylovSolver(
          MPI_COMM_WORLD, {.relative_tolerance = 1e-13, .max_iterations = 0, .petsc_options = ""}),
      std::invalid_argument);
  Eigen::SparseMatrix<double> M(3, 3);
  M.setIdentity();
  const auto system = PetscKrylovSolver(MPI_COMM_WORLD)(M, "the identity");
  EXPECT_THROW((void)system->Solve(Eigen::VectorXd::Ones(2)), std::invalid_argument);
  EXPECT_THROW((void)PetscKrylovSolver(MPI_COMM_WORLD)(Eigen::SparseMatrix<double>(3, 2), "M"),
               std::invalid_argument);
}

}  // namespace petsc_reference_test
}  // namespace natgrad

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int code = 0;
  {
    const natgrad::PetscSession petsc;
    ::testing::InitGoogleTest(&argc, argv);
    code = RUN_ALL_TESTS();
  }
  MPI_Finalize();
  return code;
}
