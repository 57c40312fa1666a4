#include "natgrad/mpi/lowest_error.h"

#include <array>
#include <exception>
#include <stdexcept>

namespace natgrad::mpi {

PieceError PieceError::Current(long long index) {
  try {
    throw;
  } catch (const std::invalid_argument& e) {
    return {index, true, e.what()};
  } catch (const std::exception& e) {
    return {index, false, e.what()};
  } catch (...) {
    return {index, false, "an exception that is no std::exception"};
  }
}

void ThrowLowestError(const PieceError& mine, const std::string& noun, MPI_Comm communicator) {
  int rank = 0, size = 1;
  MPI_Comm_rank(communicator, &rank);
  MPI_Comm_size(communicator, &size);
  long long lowest = LLONG_MAX;
  MPI_Allreduce(&mine.index, &lowest, 1, MPI_LONG_LONG, MPI_MIN, communicator);
  if (lowest == LLONG_MAX) return;
  // A piece is computed on one rank: the one that holds the lowest.
  const int candidate = mine.index == lowest ? rank : size;
  int owner = size;
  MPI_Allreduce(&candidate, &owner, 1, MPI_INT, MPI_MIN, communicator);
  std::array<long long, 2> header = {mine.invalid_argument ? 1 : 0,
                                     static_cast<long long>(mine.what.size())};
  MPI_Bcast(header.data(), 2, MPI_LONG_LONG, owner, communicator);
  std::string what = rank == owner ? mine.what : std::string(header[1], '\0');
  MPI_Bcast(what.data(), static_cast<int>(header[1]), MPI_CHAR, owner, communicator);
  const std::string message = noun + " " + std::to_string(lowest) + " (rank " +
                              std::to_string(owner) + " of " + std::to_string(size) + "): " + what;
  if (header[0] != 0) throw std::invalid_argument(message);
  throw std::runtime_error(message);
}

}  // namespace natgrad::mpi
