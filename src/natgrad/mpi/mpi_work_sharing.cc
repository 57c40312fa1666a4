#include "natgrad/mpi/mpi_work_sharing.h"

#include <climits>
#include <numeric>
#include <stdexcept>

#include "natgrad/mpi/fatal_signal_report.h"
#include "natgrad/mpi/lowest_error.h"

namespace natgrad::mpi {
namespace {

// How many of pieces 0 … n − 1 rank r of K computes: i = r, r + K, … < n.
int PiecesOf(long long n, int r, int K) {
  return n > r ? static_cast<int>((n - r - 1) / K + 1) : 0;
}

// The displacements of consecutive blocks of `counts`.
std::vector<int> Offsets(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  return offsets;
}

}  // namespace

MpiWorkSharing::MpiWorkSharing(MPI_Comm communicator) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) throw std::invalid_argument("MpiWorkSharing: MPI is not initialised");
  MPI_Comm_dup(communicator, &communicator_);
  MPI_Comm_rank(communicator_, &rank_);
  MPI_Comm_size(communicator_, &size_);
}

MpiWorkSharing::~MpiWorkSharing() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Comm_free(&communicator_);
}

std::vector<std::string> MpiWorkSharing::All(long long count, const std::string& noun,
                                             const Piece& piece) const {
  if (count < 0 || count > INT_MAX) {
    throw std::invalid_argument("MpiWorkSharing: the count of " + noun +
                                " pieces must lie in [0, " + std::to_string(INT_MAX) + "], got " +
                                std::to_string(count));
  }
  const int own = PiecesOf(count, rank_, size_);
  std::vector<std::string> mine(own);
  std::vector<PieceError> errors(own);
  {
    const FatalSignalReport report(rank_, size_, noun);
#pragma omp parallel for schedule(dynamic)
    for (int j = 0; j < own; ++j) {
      const long long index = rank_ + static_cast<long long>(j) * size_;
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
  ThrowLowestError(first, noun, communicator_);

  // Every piece's length, then every piece's bytes, each gathered in rank blocks.
  std::vector<int> pieces(size_);
  for (int r = 0; r < size_; ++r) pieces[r] = PiecesOf(count, r, size_);
  std::vector<long long> my_lengths, lengths(count);
  for (const std::string& s : mine) my_lengths.push_back(static_cast<long long>(s.size()));
  const std::vector<int> piece_offsets = Offsets(pieces);
  MPI_Allgatherv(my_lengths.data(), own, MPI_LONG_LONG, lengths.data(), pieces.data(),
                 piece_offsets.data(), MPI_LONG_LONG, communicator_);
  std::vector<int> bytes(size_);
  long long total = 0;
  for (int r = 0; r < size_; ++r) {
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
  my_bytes.reserve(static_cast<std::size_t>(bytes[rank_]));
  for (const std::string& s : mine) my_bytes += s;
  const std::vector<int> byte_offsets = Offsets(bytes);
  MPI_Allgatherv(my_bytes.data(), bytes[rank_], MPI_BYTE, all.data(), bytes.data(),
                 byte_offsets.data(), MPI_BYTE, communicator_);

  std::vector<std::string> results(count);
  for (int r = 0; r < size_; ++r) {
    std::size_t at = static_cast<std::size_t>(byte_offsets[r]);
    for (int j = 0; j < pieces[r]; ++j) {
      const auto length = static_cast<std::size_t>(lengths[piece_offsets[r] + j]);
      results[r + static_cast<long long>(j) * size_] = all.substr(at, length);
      at += length;
    }
  }
  return results;
}

}  // namespace natgrad::mpi
