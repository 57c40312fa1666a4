// The fault path of the MPI batch runner, for mpi_faults_test.sh:
//
//   mpirun -n K mpi_fault_probe throw|abort|segv RANK BATCH OUTPUT
//
// computes a 40-row sample on the job's ranks, in rounds of 8 rows, where RANK meets a planted
// fault in BATCH (an exception, abort(), a null-pointer write); only if the sample completes
// does rank 0 write it to OUTPUT (through a temporary file and a rename). Exit 0 done, 1 the
// agreed error (printed by rank 0), 2 bad arguments.
#include <mpi.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "natgrad/verify/mpi/mpi_batch_runner.h"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc != 5) {
    std::cerr << "usage: mpi_fault_probe throw|abort|segv RANK BATCH OUTPUT\n";
    MPI_Finalize();
    return 2;
  }
  const std::string mode = argv[1];
  const int faulty_rank = std::atoi(argv[2]);
  const long long faulty_batch = std::atoll(argv[3]);
  const std::filesystem::path output = argv[4];
  int code = 0;
  {
    const natgrad::verify::MpiBatchRunner runner(MPI_COMM_WORLD, 8);
    try {
      const Eigen::MatrixXd sample = runner.Rows(40, 2, [&](long long b) -> Eigen::VectorXd {
        if (runner.rank() == faulty_rank && b == faulty_batch) {
          if (mode == "throw") throw std::runtime_error("planted fault");
          if (mode == "abort") std::abort();
          if (mode == "segv") std::raise(SIGSEGV);
        }
        return Eigen::Vector2d(static_cast<double>(b), 2.0 * static_cast<double>(b));
      });
      if (runner.rank() == 0) {
        const std::filesystem::path temporary = output.string() + ".partial";
        std::ofstream(temporary) << sample << "\n";
        std::filesystem::rename(temporary, output);
      }
    } catch (const std::exception& e) {
      if (runner.rank() == 0) std::cerr << "mpi_fault_probe: " << e.what() << "\n";
      code = 1;
    }
  }
  MPI_Finalize();
  return code;
}
