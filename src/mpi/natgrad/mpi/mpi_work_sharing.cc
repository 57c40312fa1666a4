#include "natgrad/mpi/mpi_work_sharing.h"

#include <climits>
#include <stdexcept>

#include "natgrad/mpi/fatal_signal_report.h"
#include "natgrad/mpi/lowest_error.h"
#include "natgrad/mpi/round_robin.h"

namespace natgrad::mpi {

MpiWorkSharing::MpiWorkSharing(MPI_Comm communicator)
    : communicator_(communicator, "MpiWorkSharing") {}

std::vector<std::string> MpiWorkSharing::All(long long count, const std::string& noun,
                                             const Piece& piece) const {
  if (count < 0 || count > INT_MAX) {
    throw std::invalid_argument("MpiWorkSharing: the count of " + noun +
                                " pieces must lie in [0, " + std::to_string(INT_MAX) + "], got " +
                                std::to_string(count));
  }
  const int rank = communicator_.rank(), size = communicator_.size();
  const auto own = static_cast<int>(RoundRobinCount(count, rank, size));
  std::vector<std::string> mine(own);
  std::vector<PieceError> errors(own);
  {
    const FatalSignalReport report(rank, size, noun);
#pragma omp parallel for schedule(dynamic)
    for (int j = 0; j < own; ++j) {
      const long long index = rank + static_cast<long long>(j) * size;
      FatalSignalReport::Working(index);
      try {
        mine[j] = piece(index);
      } catch (...) {
        errors[j] = PieceError::Current(index);
      }
      FatalSignalReport::Working(-1);
    }
  }
  PieceError first;
  for (const PieceError& e : errors) {
    if (e.index < first.index) first = e;
  }
  ThrowLowestError(first, noun, communicator_.get());

  // Every piece's length, then every piece's bytes, each gathered in rank blocks.
  std::vector<int> pieces(size);
  for (int r = 0; r < size; ++r) pieces[r] = static_cast<int>(RoundRobinCount(count, r, size));
  std::vector<long long> my_lengths, lengths(count);
  for (const std::string& s : mine) my_lengths.push_back(static_cast<long long>(s.size()));
  const std::vector<int> piece_offsets = BlockOffsets(pieces);
  MPI_Allgatherv(my_lengths.data(), own, MPI_LONG_LONG, lengths.data(), pieces.data(),
                 piece_offsets.data(), MPI_LONG_LONG, communicator_.get());
  std::vector<int> bytes(size);
  long long total = 0;
  for (int r = 0; r < size; ++r) {
    long long rank_bytes = 0;
    for (int j = 0; j < pieces[r]; ++j) rank_bytes += lengths[piece_offsets[r] + j];
    total += rank_bytes;
    if (rank_bytes > INT_MAX || total > INT_MAX) {
      throw std::runtime_error("the " + noun + " results come to more than " +
                               std::to_string(INT_MAX) +
                               " bytes, more than one MPI exchange holds");
    }
    bytes[r] = static_cast<int>(rank_bytes);
  }
  std::string my_bytes, all(static_cast<std::size_t>(total), '\0');
  my_bytes.reserve(static_cast<std::size_t>(bytes[rank]));
  for (const std::string& s : mine) my_bytes += s;
  const std::vector<int> byte_offsets = BlockOffsets(bytes);
  MPI_Allgatherv(my_bytes.data(), bytes[rank], MPI_BYTE, all.data(), bytes.data(),
                 byte_offsets.data(), MPI_BYTE, communicator_.get());

  std::vector<std::string> results(count);
  for (int r = 0; r < size; ++r) {
    std::size_t at = static_cast<std::size_t>(byte_offsets[r]);
    for (int j = 0; j < pieces[r]; ++j) {
      const auto length = static_cast<std::size_t>(lengths[piece_offsets[r] + j]);
      results[r + static_cast<long long>(j) * size] = all.substr(at, length);
      at += length;
    }
  }
  return results;
}

}  // namespace natgrad::mpi
