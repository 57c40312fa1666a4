// The distributed paths on MPI ranks (docs/distributed.md), run as
//   mpirun -n K build/bench/mpi_benchmark --benchmark_repetitions=3
// Every rank runs every benchmark with the same fixed iteration count (the work is collective);
// rank 0 alone reports. NATGRAD_BENCHMARK_LARGE=1 adds the 10⁷-state gridworld (18 GB a rank).
//   BM_GridworldReferencePetsc: exact V, Q, J, ∇J and F of the slippery gridworld (as
//     mdp_benchmark's BM_GridworldReference, which takes UMFPACK) with PETSc's GMRES and
//     BoomerAMG over the ranks; the MDP is built once, outside the timing.
#include <mpi.h>

#include <cstdlib>
#include <map>
#include <memory>

#include <benchmark/benchmark.h>

#include "natgrad/model/gridworld.h"
#include "natgrad/petsc/petsc_system.h"
#include "natgrad/reference/finite_mdp_reference.h"

namespace natgrad {

struct GridworldCase {
  FiniteMdp mdp;
  GibbsPolicy policy;
};

// The gridworld of mdp_benchmark (slip 0.1, γ = 0.99, north and east preferred), built once.
const GridworldCase& CachedGridworld(Eigen::Index side) {
  static std::map<Eigen::Index, std::unique_ptr<GridworldCase>> cache;
  auto& g = cache[side];
  if (!g) {
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(12);
    theta(0) = theta(3) = 1.0;
    g = std::make_unique<GridworldCase>(
        GridworldCase{natgrad::Gridworld(side, side, 0.1, 0.99),
                      GibbsPolicy(side * side, 4, GridworldFeatures(side, side), theta)});
  }
  return *g;
}

void BM_GridworldReferencePetsc(benchmark::State& state) {
  const GridworldCase& g = CachedGridworld(state.range(0));
  const SparseSystemFactory petsc = PetscKrylovSolver(MPI_COMM_WORLD);
  for (auto _ : state) {
    const reference::FiniteMdpReference ref(g.mdp, g.policy, petsc);
    benchmark::DoNotOptimize(ref.Gradient().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0) * state.range(0));
}
BENCHMARK(BM_GridworldReferencePetsc)->Arg(300)->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GridworldReferencePetsc)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace natgrad

// Reports nothing: the ranks other than 0.
class SilentReporter : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>&) override {}
};

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  {
    const natgrad::PetscSession petsc;
    if (std::getenv("NATGRAD_BENCHMARK_LARGE") != nullptr) {
      benchmark::RegisterBenchmark("BM_GridworldReferencePetsc",
                                   natgrad::BM_GridworldReferencePetsc)
          ->Arg(3163)
          ->Iterations(1)
          ->Unit(benchmark::kSecond);
    }
    benchmark::Initialize(&argc, argv);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    SilentReporter silent;
    if (rank == 0) {
      benchmark::RunSpecifiedBenchmarks();
    } else {
      benchmark::RunSpecifiedBenchmarks(&silent);
    }
  }
  MPI_Finalize();
  return 0;
}
