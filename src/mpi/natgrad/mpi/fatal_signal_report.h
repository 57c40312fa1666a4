// A rank that dies of a signal names itself and its piece of work before it goes. While a
// FatalSignalReport lives, SIGSEGV, SIGBUS, SIGFPE, SIGILL or SIGABRT on this rank first writes
// "natgrad: rank R of K died of signal S in <noun> B" to stderr, B the piece the dying thread was
// computing (−1: none), then goes to the handler installed before (MPI's prints a backtrace, the
// default ends the process), and the MPI launcher ends the job. One report lives at a time.
#ifndef NATGRAD_MPI_FATAL_SIGNAL_REPORT_H_
#define NATGRAD_MPI_FATAL_SIGNAL_REPORT_H_

#include <string>

namespace natgrad::mpi {

class FatalSignalReport {
 public:
  // `noun` is cut to 31 characters.
  FatalSignalReport(int rank, int size, const std::string& noun);
  // Restores the handlers installed before.
  ~FatalSignalReport();
  FatalSignalReport(const FatalSignalReport&) = delete;
  FatalSignalReport& operator=(const FatalSignalReport&) = delete;

  // The piece the calling thread computes from now on (−1: none).
  static void Working(long long index);
};

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_FATAL_SIGNAL_REPORT_H_
