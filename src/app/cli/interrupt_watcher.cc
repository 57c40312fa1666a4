#include "interrupt_watcher.h"

#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <thread>

#include "natgrad/io/interrupt_cleanup.h"

namespace natgrad::app::cli {
namespace {

int signal_pipe[2] = {-1, -1};

// Async-signal-safe: hands the signal to the watcher thread. Whichever thread the signal
// lands on (libraries start threads of their own before main), it ends up there.
void ForwardSignal(int signal) {
  const int saved = errno;
  const unsigned char number = static_cast<unsigned char>(signal);
  if (write(signal_pipe[1], &number, 1) < 0) {
    // the pipe is full only if a signal is already on its way: nothing lost
  }
  errno = saved;
}

[[noreturn]] void EndAfter(int signal) {
  RunInterruptCleanup();
  char message[96];
  const int length = std::snprintf(message, sizeof message,
                                   "\nnatgrad: interrupted (SIG%s): no output was written\n",
                                   sigabbrev_np(signal));
  if (write(STDERR_FILENO, message, static_cast<std::size_t>(length)) < 0) {
    // nothing more to do: the program ends either way
  }
  _exit(128 + signal);
}

}  // namespace

void WatchForInterrupts() {
  if (pipe2(signal_pipe, O_CLOEXEC) != 0) return;  // then the default actions apply
  std::thread([] {
    unsigned char number = 0;
    while (read(signal_pipe[0], &number, 1) < 0 && errno == EINTR) {
    }
    EndAfter(number);
  }).detach();
  struct sigaction action {};
  action.sa_handler = ForwardSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  // Every signal whose default action ends the process and that a handler may take: SIGPIPE
  // (a closed pipe's reader, `natgrad report | head`), SIGQUIT, the user and timer signals.
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGUSR2, SIGALRM, SIGVTALRM,
                SIGPROF, SIGXCPU, SIGXFSZ}) {
    struct sigaction previous {};
    sigaction(s, nullptr, &previous);
    // An inherited "ignore" (nohup, a background job of a script; SIGPIPE ignored, whose writes
    // then fail with EPIPE and are reported) is kept, as the shell meant.
    if (previous.sa_handler == SIG_IGN && s != SIGTERM) continue;
    sigaction(s, &action, nullptr);
  }
}

}  // namespace natgrad::app::cli
