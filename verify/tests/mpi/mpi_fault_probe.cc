// The fault paths of the MPI work sharing, as a check and as an experiment use it, for mpi_test.sh:
//
//   mpirun -n K mpi_fault_probe batches|policies throw|abort|segv RANK INDEX OUTPUT
//
// computes 40 batches (a verdict's sample, in rounds of 8 rows) or 40 policies' results (an
// experiment's runs) on the job's ranks, where RANK meets a planted fault in batch or policy
// INDEX (an exception, abort(), a null-pointer write); only if the work completes does rank 0
// write it to OUTPUT (through a temporary file and a rename). Exit 0 done, 1 the agreed error
// (printed by rank 0), 2 bad arguments.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "natgrad/mpi/mpi_work_sharing.h"

namespace {

void MaybeFault(const std::string& mode, bool here) {
  if (!here) return;
  if (mode == "throw") throw std::runtime_error("planted fault");
  if (mode == "abort") std::abort();
  if (mode == "segv") std::raise(SIGSEGV);
}

// The work of `kind`, as text.
std::string Compute(const std::string& kind, const std::string& mode, int rank, int faulty_rank,
                    long long faulty_index) {
  // A check's batches, in rounds of 8 and in order on each rank (as a verdict computes them),
  // or an experiment's policies on the ranks' threads.
  const bool batches = kind == "batches";
  const natgrad::mpi::MpiWorkSharing sharing(MPI_COMM_WORLD);
  std::ostringstream text;
  for (long long first = 0; first < 40; first += batches ? 8 : 40) {
    for (const std::string& result : sharing.All(
             first, batches ? 8 : 40, batches ? "batch" : "policy",
             [&](long long i) {
               MaybeFault(mode, rank == faulty_rank && i == faulty_index);
               return std::to_string(i * i);
             },
             batches ? natgrad::WorkSharing::Threads::kInOrder
                     : natgrad::WorkSharing::Threads::kThreads)) {
      text << result << "\n";
    }
  }
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  const std::string kind = argc == 6 ? argv[1] : "";
  if (kind != "batches" && kind != "policies") {
    std::cerr << "usage: mpi_fault_probe batches|policies throw|abort|segv RANK INDEX OUTPUT\n";
    MPI_Finalize();
    return 2;
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::filesystem::path output = argv[5];
  int code = 0;
  try {
    const std::string text = Compute(kind, argv[2], rank, std::atoi(argv[3]), std::atoll(argv[4]));
    if (rank == 0) {
      const std::filesystem::path temporary = output.string() + ".partial";
      std::ofstream(temporary) << text;
      std::filesystem::rename(temporary, output);
    }
  } catch (const std::exception& e) {
    if (rank == 0) std::cerr << "mpi_fault_probe: " << e.what() << "\n";
    code = 1;
  }
  MPI_Finalize();
  return code;
}
