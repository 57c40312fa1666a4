#include "natgrad/mpi/mpi_work_sharing.h"

#include <climits>
#include <numeric>
#include <stdexcept>

#include "natgrad/mpi/fatal_signal_report.h"
#include "natgrad/mpi/lowest_error.h"
#include "natgrad/mpi/private_communicator.h"

namespace natgrad::mpi {
namespace {

// The pieces of first … first + count − 1 that rank r of K computes: index ≡ r (mod K).
struct Share {
  long long start;  // its lowest index
  int count;
};

Share ShareOf(long long first, long long count, int r, int K) {
  const long long start = first + ((r - first) % K + K) % K;
  const long long end = first + count;
  return {start, start < end ? static_cast<int>((end - 1 - start) / K + 1) : 0};
}

// The displacements of consecutive blocks of `counts` (Allgatherv's displs).
std::vector<int> BlockOffsets(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  return offsets;
}

}  // namespace

MpiWorkSharing::MpiWorkSharing(MPI_Comm communicator)
    : communicator_(std::make_unique<const PrivateCommunicator>(communicator, "MpiWorkSharing")) {}

MpiWorkSharing::~MpiWorkSharing() = default;

int MpiWorkSharing::rank() const { return communicator_->rank(); }
int MpiWorkSharing::size() const { return communicator_->size(); }

std::vector<std::string> MpiWorkSharing::All(long long first, long long count,
                                             const std::string& noun, const Piece& piece,
                                             Threads threads) const {
  if (first < 0 || count < 0 || count > INT_MAX) {
    throw std::invalid_argument("MpiWorkSharing: the " + noun + " pieces must be first >= 0 and " +
                                "count in [0, " + std::to_string(INT_MAX) + "], got first " +
                                std::to_string(first) + ", count " + std::to_string(count));
  }
  const int rank = communicator_->rank(), size = communicator_->size();
  const Share own = ShareOf(first, count, rank, size);
  std::vector<std::string> mine(own.count);
  std::vector<PieceError> errors(own.count);
  {
    const FatalSignalReport report(rank, size, noun);
#pragma omp parallel for schedule(dynamic) if (threads == Threads::kThreads)
    for (int j = 0; j < own.count; ++j) {
      const long long index = own.start + static_cast<long long>(j) * size;
      FatalSignalReport::Working(index);
      try {
        mine[j] = piece(index);
      } catch (...) {
        errors[j] = PieceError::Current(index);
      }
      FatalSignalReport::Working(-1);
    }
  }
  PieceError lowest;
  for (const PieceError& e : errors) {
    if (e.index < lowest.index) lowest = e;
  }
  ThrowLowestError(lowest, noun, communicator_->get());

  // Every piece's length, then every piece's bytes, each gathered in rank blocks.
  std::vector<Share> shares(size);
  std::vector<int> pieces(size);
  for (int r = 0; r < size; ++r) {
    shares[r] = ShareOf(first, count, r, size);
    pieces[r] = shares[r].count;
  }
  std::vector<long long> my_lengths, lengths(count);
  for (const std::string& s : mine) my_lengths.push_back(static_cast<long long>(s.size()));
  const std::vector<int> piece_offsets = BlockOffsets(pieces);
  MPI_Allgatherv(my_lengths.data(), own.count, MPI_LONG_LONG, lengths.data(), pieces.data(),
                 piece_offsets.data(), MPI_LONG_LONG, communicator_->get());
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
                 byte_offsets.data(), MPI_BYTE, communicator_->get());

  std::vector<std::string> results(count);
  for (int r = 0; r < size; ++r) {
    std::size_t at = static_cast<std::size_t>(byte_offsets[r]);
    for (int j = 0; j < pieces[r]; ++j) {
      const auto length = static_cast<std::size_t>(lengths[piece_offsets[r] + j]);
      results[shares[r].start - first + static_cast<long long>(j) * size] = all.substr(at, length);
      at += length;
    }
  }
  return results;
}

}  // namespace natgrad::mpi
