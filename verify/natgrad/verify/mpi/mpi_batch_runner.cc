#include "natgrad/verify/mpi/mpi_batch_runner.h"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <climits>
#include <csignal>
#include <stdexcept>
#include <string>
#include <vector>

namespace natgrad::verify {
namespace {

// What the fatal-signal handler reports: the rank and the batch in progress (−1: none).
std::atomic<long long> g_batch{-1};
int g_rank = 0, g_size = 1;

constexpr std::array<int, 5> kFatalSignals = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
std::array<struct sigaction, kFatalSignals.size()> g_previous;

// Appends the decimal digits of v (async-signal-safe: no allocation, no locale).
char* AppendNumber(char* out, long long v) {
  char digits[24];
  int n = 0;
  const bool negative = v < 0;
  unsigned long long u = negative ? 0ULL - static_cast<unsigned long long>(v) : v;
  do {
    digits[n++] = static_cast<char>('0' + u % 10);
    u /= 10;
  } while (u != 0);
  if (negative) *out++ = '-';
  while (n > 0) *out++ = digits[--n];
  return out;
}

char* AppendText(char* out, const char* text) {
  while (*text != '\0') *out++ = *text++;
  return out;
}

// Names the rank, the signal and the batch, then hands the signal to whoever handled it before
// (MPI's own handler prints a backtrace; the default ends the process).
void ReportFatalSignal(int signal) {
  char message[160];
  char* end = AppendText(message, "natgrad: rank ");
  end = AppendNumber(end, g_rank);
  end = AppendText(end, " of ");
  end = AppendNumber(end, g_size);
  end = AppendText(end, " died of signal ");
  end = AppendNumber(end, signal);
  end = AppendText(end, " in batch ");
  end = AppendNumber(end, g_batch.load());
  *end++ = '\n';
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, message, end - message);
  for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
    if (kFatalSignals[k] == signal) sigaction(signal, &g_previous[k], nullptr);
  }
  raise(signal);
}

// Reports a fatal signal while it lives (one sample's computation).
class FatalSignalReport {
 public:
  FatalSignalReport(int rank, int size) {
    g_rank = rank;
    g_size = size;
    struct sigaction action {};
    action.sa_handler = ReportFatalSignal;
    sigemptyset(&action.sa_mask);
    for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
      sigaction(kFatalSignals[k], &action, &g_previous[k]);
    }
  }
  ~FatalSignalReport() {
    for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
      sigaction(kFatalSignals[k], &g_previous[k], nullptr);
    }
    g_batch = -1;
  }
  FatalSignalReport(const FatalSignalReport&) = delete;
  FatalSignalReport& operator=(const FatalSignalReport&) = delete;
};

// The first error of this rank in a round: its batch (LLONG_MAX: none), kind and message.
struct RoundError {
  long long batch = LLONG_MAX;
  int invalid_argument = 0;
  std::string what;
};

// The round's lowest failing batch, agreed by every rank, thrown on every rank.
void ThrowAgreedError(const RoundError& mine, long long start, int rank, int size, MPI_Comm comm) {
  long long lowest = LLONG_MAX;
  MPI_Allreduce(&mine.batch, &lowest, 1, MPI_LONG_LONG, MPI_MIN, comm);
  if (lowest == LLONG_MAX) return;
  const int owner = static_cast<int>((lowest - start) % size);
  std::array<long long, 2> header = {mine.invalid_argument,
                                     static_cast<long long>(mine.what.size())};
  MPI_Bcast(header.data(), 2, MPI_LONG_LONG, owner, comm);
  std::string what = rank == owner ? mine.what : std::string(header[1], '\0');
  MPI_Bcast(what.data(), static_cast<int>(header[1]), MPI_CHAR, owner, comm);
  const std::string message = "batch " + std::to_string(lowest) + " (rank " +
                              std::to_string(owner) + " of " + std::to_string(size) + "): " + what;
  if (header[0] != 0) throw std::invalid_argument(message);
  throw std::runtime_error(message);
}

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
  const FatalSignalReport report(rank_, size_);
  // A round's exchange stays below 2²⁷ numbers (MPI counts are int).
  const long long limit = std::max<long long>(1, (1LL << 27) / std::max<Eigen::Index>(columns, 1));
  const long long round =
      (std::min(rows_per_round_, limit) + size_ - 1) / size_ * static_cast<long long>(size_);
  std::vector<double> mine, all;
  std::vector<int> counts(size_), offsets(size_);
  for (long long start = 0; start < rows; start += round) {
    const long long n = std::min(round, rows - start);
    mine.clear();
    RoundError error;
    for (long long i = rank_; i < n; i += size_) {
      g_batch = start + i;
      try {
        const Eigen::VectorXd row = estimate(start + i);
        if (row.size() != columns) {
          throw std::logic_error("the row has " + std::to_string(row.size()) + " entries, not " +
                                 std::to_string(columns));
        }
        mine.insert(mine.end(), row.data(), row.data() + columns);
      } catch (const std::exception& e) {
        error = {start + i, dynamic_cast<const std::invalid_argument*>(&e) != nullptr, e.what()};
        break;
      } catch (...) {
        error = {start + i, 0, "an exception that is no std::exception"};
        break;
      }
    }
    g_batch = -1;
    ThrowAgreedError(error, start, rank_, size_, communicator_);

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
