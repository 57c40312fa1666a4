#include "natgrad/verify/mpi/mpi_batch_runner.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/mpi/fatal_signal_report.h"
#include "natgrad/mpi/lowest_error.h"

namespace natgrad::verify {
namespace {

// Rows of a round of n rows that rank r computes: i = r, r + K, … < n.
long long RowsOf(long long n, int r, int K) { return n > r ? (n - r - 1) / K + 1 : 0; }

}  // namespace

MpiBatchRunner::MpiBatchRunner(MPI_Comm communicator, long long rows_per_round)
    : rows_per_round_(rows_per_round) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) throw std::invalid_argument("MpiBatchRunner: MPI is not initialised");
  if (rows_per_round < 1) {
    throw std::invalid_argument("rows_per_round: must be >= 1, got " +
                                std::to_string(rows_per_round));
  }
  MPI_Comm_dup(communicator, &communicator_);
  MPI_Comm_rank(communicator_, &rank_);
  MPI_Comm_size(communicator_, &size_);
}

MpiBatchRunner::~MpiBatchRunner() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Comm_free(&communicator_);
}

Eigen::MatrixXd MpiBatchRunner::Rows(long long rows, Eigen::Index columns,
                                     const RowEstimate& estimate) const {
  Eigen::MatrixXd sample(rows, columns);
  const mpi::FatalSignalReport report(rank_, size_, "batch");
  // A round's exchange stays below 2²⁷ numbers (MPI counts are int).
  const long long limit = std::max<long long>(1, (1LL << 27) / std::max<Eigen::Index>(columns, 1));
  const long long round =
      (std::min(rows_per_round_, limit) + size_ - 1) / size_ * static_cast<long long>(size_);
  std::vector<double> mine, all;
  std::vector<int> counts(size_), offsets(size_);
  for (long long start = 0; start < rows; start += round) {
    const long long n = std::min(round, rows - start);
    mine.clear();
    mpi::PieceError error;
    for (long long i = rank_; i < n; i += size_) {
      mpi::FatalSignalReport::Working(start + i);
      try {
        const Eigen::VectorXd row = estimate(start + i);
        if (row.size() != columns) {
          throw std::logic_error("the row has " + std::to_string(row.size()) + " entries, not " +
                                 std::to_string(columns));
        }
        mine.insert(mine.end(), row.data(), row.data() + columns);
      } catch (...) {
        error = mpi::PieceError::Current(start + i);
        break;
      }
    }
    mpi::FatalSignalReport::Working(-1);
    mpi::ThrowLowestError(error, "batch", communicator_);

    for (int r = 0, offset = 0; r < size_; ++r) {
      counts[r] = static_cast<int>(RowsOf(n, r, size_) * columns);
      offsets[r] = offset;
      offset += counts[r];
    }
    all.resize(static_cast<std::size_t>(n * columns));
    MPI_Allgatherv(mine.data(), counts[rank_], MPI_DOUBLE, all.data(), counts.data(),
                   offsets.data(), MPI_DOUBLE, communicator_);
    for (int r = 0; r < size_; ++r) {
      const double* block = all.data() + offsets[r];
      for (long long j = 0; j < RowsOf(n, r, size_); ++j) {
        sample.row(start + r + j * size_) =
            Eigen::Map<const Eigen::RowVectorXd>(block + j * columns, columns);
      }
    }
  }
  return sample;
}

}  // namespace natgrad::verify
