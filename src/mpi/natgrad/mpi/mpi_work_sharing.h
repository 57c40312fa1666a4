// Independent pieces of work spread over the ranks of an MPI job (natgrad::mpi, built when MPI
// is found): an experiment's runs, a calibration run's verdicts, a verdict's batch estimates
// (VerdictOptions::work_sharing). Every rank runs the same computation with the same options and
// gives it the same WorkSharing; piece i is computed on rank i mod K (on that rank's OpenMP
// threads, or in index order), and every rank receives every result in index order, bit for bit
// as computed. So every rank holds what a single process would have computed, and whatever
// follows from it (verdicts, summaries, CSV, JSON) is the same on 1, 2 or K ranks, and the same
// as without MPI.
//
// Faults end the whole step on every rank, never a part of it: a piece that throws on some
// rank makes every rank throw the lowest failing piece's error, "<noun> B (rank R of K): <what>"
// (std::invalid_argument if the original was one, std::runtime_error otherwise); a rank that
// dies of a signal (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) first writes "natgrad: rank R of K
// died of signal S in <noun> B" to stderr, and the launcher ends the job.
#ifndef NATGRAD_MPI_MPI_WORK_SHARING_H_
#define NATGRAD_MPI_MPI_WORK_SHARING_H_

#include <mpi.h>

#include <memory>

#include "natgrad/math/work_sharing.h"

namespace natgrad::mpi {

class PrivateCommunicator;

class MpiWorkSharing final : public WorkSharing {
 public:
  // Shares the work among `communicator`'s ranks (on a duplicate of it: the caller's messages
  // never mix with these). Collective: every rank constructs it together.
  // @throws std::invalid_argument if MPI is not initialised.
  explicit MpiWorkSharing(MPI_Comm communicator);
  ~MpiWorkSharing() override;

  int rank() const;
  int size() const;

  // Collective: every rank calls it with the same first, count, noun and threads.
  // @throws std::invalid_argument if first < 0 or count ∉ [0, 2³¹ − 1]; std::runtime_error if
  //   a rank's results, or all of them, exceed 2³¹ − 1 bytes (MPI's counts are int); what a
  //   piece throws, as above.
  [[nodiscard]] std::vector<std::string> All(long long first, long long count,
                                             const std::string& noun, const Piece& piece,
                                             Threads threads) const override;

 private:
  std::unique_ptr<const PrivateCommunicator> communicator_;
};

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_MPI_WORK_SHARING_H_
