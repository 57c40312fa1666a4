// A duplicate of an MPI communicator that one object keeps for its own collective calls, so
// that they never mix with the caller's messages. Collective: every rank constructs it
// together. Freed on destruction, unless MPI has been finalised by then.
#ifndef NATGRAD_MPI_PRIVATE_COMMUNICATOR_H_
#define NATGRAD_MPI_PRIVATE_COMMUNICATOR_H_

#include <mpi.h>

#include <string>

namespace natgrad::mpi {

class PrivateCommunicator {
 public:
  // @throws std::invalid_argument "<owner>: MPI is not initialised".
  PrivateCommunicator(MPI_Comm communicator, const std::string& owner);
  ~PrivateCommunicator();
  PrivateCommunicator(const PrivateCommunicator&) = delete;
  PrivateCommunicator& operator=(const PrivateCommunicator&) = delete;

  MPI_Comm get() const { return communicator_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  MPI_Comm communicator_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
};

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_PRIVATE_COMMUNICATOR_H_
