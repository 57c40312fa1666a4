// An experiment's independent runs spread over the ranks of an MPI job (natgrad::mpi, built
// when MPI is found). Every rank runs the same experiment with the same options and gives it
// the same WorkSharing; piece i is computed on rank i mod K (by that rank's OpenMP threads),
// and every rank receives every result in index order, bit for bit as computed. So every rank
// holds what a single process would have computed, and whatever follows from it (summaries,
// CSV, JSON) is the same on 1, 2 or K ranks, and the same as without MPI.
//
// Faults end the whole step on every rank, never a part of it: a piece that throws on some
// rank makes every rank throw the lowest failing piece's error, "<noun> B (rank R of K): <what>"
// (lowest_error.h); a rank that dies of a signal names itself and its piece
// (fatal_signal_report.h) and the launcher ends the job.
#ifndef NATGRAD_MPI_MPI_WORK_SHARING_H_
#define NATGRAD_MPI_MPI_WORK_SHARING_H_

#include <mpi.h>

#include "natgrad/math/work_sharing.h"
#include "natgrad/mpi/private_communicator.h"

namespace natgrad::mpi {

class MpiWorkSharing final : public WorkSharing {
 public:
  // Shares the work among `communicator`'s ranks (on a duplicate of it: the caller's messages
  // never mix with these). Collective: every rank constructs it together.
  // @throws std::invalid_argument if MPI is not initialised.
  explicit MpiWorkSharing(MPI_Comm communicator);

  int rank() const { return communicator_.rank(); }
  int size() const { return communicator_.size(); }

  // Collective: every rank calls it with the same count and noun.
  // @throws std::invalid_argument if count ∉ [0, 2³¹ − 1]; std::runtime_error if a rank's
  //   results, or all of them, exceed 2³¹ − 1 bytes (MPI's counts are int); what a piece
  //   throws, as above.
  [[nodiscard]] std::vector<std::string> All(long long count, const std::string& noun,
                                             const Piece& piece) const override;

 private:
  PrivateCommunicator communicator_;
};

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_MPI_WORK_SHARING_H_
