#include "natgrad/verify/mpi/mpi_batch_runner.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/mpi/fatal_signal_report.h"
#include "natgrad/mpi/lowest_error.h"
#include "natgrad/mpi/round_robin.h"

namespace natgrad::verify {

MpiBatchRunner::MpiBatchRunner(MPI_Comm communicator, long long rows_per_round)
    : communicator_(communicator, "MpiBatchRunner"), rows_per_round_(rows_per_round) {
  if (rows_per_round < 1) {
    throw std::invalid_argument("rows_per_round: must be >= 1, got " +
                                std::to_string(rows_per_round));
  }
}

Eigen::MatrixXd MpiBatchRunner::Rows(long long rows, Eigen::Index columns,
                                     const RowEstimate& estimate) const {
  const int rank = communicator_.rank(), size = communicator_.size();
  Eigen::MatrixXd sample(rows, columns);
  const mpi::FatalSignalReport report(rank, size, "batch");
  // A round's exchange stays below 2²⁷ numbers (MPI counts are int).
  const long long limit = std::max<long long>(1, (1LL << 27) / std::max<Eigen::Index>(columns, 1));
  const long long round =
      (std::min(rows_per_round_, limit) + size - 1) / size * static_cast<long long>(size);
  std::vector<double> mine, all;
  std::vector<int> counts(size);
  for (long long start = 0; start < rows; start += round) {
    const long long n = std::min(round, rows - start);
    mine.clear();
    mpi::PieceError error;
    for (long long i = rank; i < n; i += size) {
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
    mpi::ThrowLowestError(error, "batch", communicator_.get());

    for (int r = 0; r < size; ++r) {
      counts[r] = static_cast<int>(mpi::RoundRobinCount(n, r, size) * columns);
    }
    const std::vector<int> offsets = mpi::BlockOffsets(counts);
    all.resize(static_cast<std::size_t>(n * columns));
    MPI_Allgatherv(mine.data(), counts[rank], MPI_DOUBLE, all.data(), counts.data(), offsets.data(),
                   MPI_DOUBLE, communicator_.get());
    for (int r = 0; r < size; ++r) {
      const double* block = all.data() + offsets[r];
      for (long long j = 0; j < mpi::RoundRobinCount(n, r, size); ++j) {
        sample.row(start + r + j * size) =
            Eigen::Map<const Eigen::RowVectorXd>(block + j * columns, columns);
      }
    }
  }
  return sample;
}

}  // namespace natgrad::verify
