#include "natgrad/mpi/fatal_signal_report.h"

#include <unistd.h>

#include <array>
#include <csignal>

namespace natgrad::mpi {
namespace {

// What the handler reports, set before the handler is installed; the piece is per thread (the
// signals reported are synchronous: they arrive on the thread that caused them).
thread_local long long t_piece = -1;
int g_rank = 0, g_size = 1;
char g_noun[32] = "piece";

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

void ReportFatalSignal(int signal) {
  char message[192];
  char* end = AppendText(message, "natgrad: rank ");
  end = AppendNumber(end, g_rank);
  end = AppendText(end, " of ");
  end = AppendNumber(end, g_size);
  end = AppendText(end, " died of signal ");
  end = AppendNumber(end, signal);
  end = AppendText(end, " in ");
  end = AppendText(end, g_noun);
  end = AppendText(end, " ");
  end = AppendNumber(end, t_piece);
  *end++ = '\n';
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, message, end - message);
  for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
    if (kFatalSignals[k] == signal) sigaction(signal, &g_previous[k], nullptr);
  }
  raise(signal);
}

}  // namespace

FatalSignalReport::FatalSignalReport(int rank, int size, const std::string& noun) {
  g_rank = rank;
  g_size = size;
  const std::size_t n = noun.copy(g_noun, sizeof g_noun - 1);
  g_noun[n] = '\0';
  struct sigaction action {};
  action.sa_handler = ReportFatalSignal;
  sigemptyset(&action.sa_mask);
  for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
    sigaction(kFatalSignals[k], &action, &g_previous[k]);
  }
}

FatalSignalReport::~FatalSignalReport() {
  for (std::size_t k = 0; k < kFatalSignals.size(); ++k) {
    sigaction(kFatalSignals[k], &g_previous[k], nullptr);
  }
  t_piece = -1;
}

void FatalSignalReport::Working(long long index) { t_piece = index; }

}  // namespace natgrad::mpi
