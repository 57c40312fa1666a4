// The Job of a natgrad built with MPI.
#include <mpi.h>

#include <cstdlib>

#include "job.h"
#include "natgrad/mpi/mpi_work_sharing.h"

namespace natgrad::app::cli {
namespace {

// Set by Open MPI's mpirun, by PMIx launchers (srun --mpi=pmix) and by PMI ones (MPICH's
// Hydra, srun --mpi=pmi2).
bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

}  // namespace

Job::Job() {
  if (!LaunchedByMpi()) return;
  // Only the main thread calls MPI; OpenMP threads may run between the calls.
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  sharing_ = std::make_unique<mpi::MpiWorkSharing>(MPI_COMM_WORLD);
}

Job::~Job() {
  if (!sharing_) return;
  sharing_.reset();
  MPI_Finalize();
}

void Job::AbortOthers(int code) const {
  if (sharing_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

}  // namespace natgrad::app::cli
