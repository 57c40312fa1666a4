// One error for a whole MPI job: after a collective step in which ranks computed pieces of work
// (batches of a check, runs of an experiment), every rank throws the error of the lowest piece
// that failed on any rank, or none does.
#ifndef NATGRAD_MPI_LOWEST_ERROR_H_
#define NATGRAD_MPI_LOWEST_ERROR_H_

#include <mpi.h>

#include <climits>
#include <string>

namespace natgrad::mpi {

// The first error of a rank in a step: its piece (LLONG_MAX: none), whether it was a
// std::invalid_argument, and its message.
struct PieceError {
  long long index = LLONG_MAX;
  bool invalid_argument = false;
  std::string what;

  // The exception being handled, as the error of piece `index` (call inside a catch block).
  static PieceError Current(long long index);
};

// Collective: throws on every rank the error of the lowest piece among the ranks' `mine`, as
// "<noun> B (rank R of K): <what>" (std::invalid_argument if the original was one,
// std::runtime_error otherwise); returns if no rank had one.
void ThrowLowestError(const PieceError& mine, const std::string& noun, MPI_Comm communicator);

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_LOWEST_ERROR_H_
