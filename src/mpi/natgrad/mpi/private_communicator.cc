#include "natgrad/mpi/private_communicator.h"

#include <stdexcept>

namespace natgrad::mpi {

PrivateCommunicator::PrivateCommunicator(MPI_Comm communicator, const std::string& owner) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) throw std::invalid_argument(owner + ": MPI is not initialised");
  MPI_Comm_dup(communicator, &communicator_);
  MPI_Comm_rank(communicator_, &rank_);
  MPI_Comm_size(communicator_, &size_);
}

PrivateCommunicator::~PrivateCommunicator() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Comm_free(&communicator_);
}

}  // namespace natgrad::mpi
