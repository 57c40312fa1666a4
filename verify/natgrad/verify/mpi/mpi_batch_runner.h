// A verdict's batches spread over the ranks of an MPI job (natgrad::verify_mpi, built when MPI
// is found). Every rank runs the same check with the same options and gives it the same
// runner (VerdictOptions::batch_runner); the runner deals the rows of each sample out in
// rounds, row start + i of a round to rank i mod K, and gathers each round's rows on every
// rank in row order. So every rank holds the sample a single process would have drawn, bit for
// bit, and computes from it the same statistics and the same verdict: a check gives the same
// report on 1, 2 or K ranks, and the same as without MPI.
//
// Faults end the whole check on every rank, never a part of it:
//   * an estimator (or its input check) that throws on some rank: after the round, every rank
//     throws the error of the round's lowest failing batch, "batch B (rank R of K): <what>"
//     (std::invalid_argument if the original was one, std::runtime_error otherwise);
//   * a rank that dies of a signal while computing a batch (SIGSEGV, SIGBUS, SIGFPE, SIGILL,
//     SIGABRT) first writes "natgrad: rank R of K died of signal S in batch B" to stderr; the MPI
//     launcher then ends the job (mpirun names the rank too).
#ifndef NATGRAD_VERIFY_MPI_MPI_BATCH_RUNNER_H_
#define NATGRAD_VERIFY_MPI_MPI_BATCH_RUNNER_H_

#include <mpi.h>

#include "natgrad/mpi/private_communicator.h"
#include "natgrad/verify/batch_runner.h"

namespace natgrad::verify {

class MpiBatchRunner final : public BatchRunner {
 public:
  // Shares the work among `communicator`'s ranks (a duplicate of it is used: the caller's
  // messages never mix with the runner's). Collective: every rank constructs it together.
  // `rows_per_round` bounds the rows exchanged at once (and how late a fault is noticed); it is
  // rounded up to a multiple of the rank count.
  // @throws std::invalid_argument if rows_per_round < 1 or MPI is not initialised.
  explicit MpiBatchRunner(MPI_Comm communicator, long long rows_per_round = 4096);

  int rank() const { return communicator_.rank(); }
  int size() const { return communicator_.size(); }

  // Collective: every rank calls it with the same rows and columns.
  [[nodiscard]] Eigen::MatrixXd Rows(long long rows, Eigen::Index columns,
                                     const RowEstimate& estimate) const override;

 private:
  mpi::PrivateCommunicator communicator_;
  long long rows_per_round_;
};

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_MPI_MPI_BATCH_RUNNER_H_
