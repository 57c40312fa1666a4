// Running a helper program (gnuplot) without std::system: posix_spawnp with the arguments as
// given (no shell), in a directory, output to a log file, in a process group of its own (a
// Ctrl-C at the terminal reaches natgrad, which ends the child, not the child directly),
// with the default signal mask and dispositions whatever natgrad blocks, registered for
// SIGKILL on interrupt (io/interrupt_cleanup.h) and killed if it outlives its time limit.
#ifndef NATGRAD_APP_REPORT_CHILD_PROCESS_H_
#define NATGRAD_APP_REPORT_CHILD_PROCESS_H_

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace natgrad::app::report {

struct ChildOutcome {
  bool started = false;    // false: the program was not found or could not be run
  int exit_status = -1;    // its exit status when it exited normally, −1 otherwise
  bool timed_out = false;  // killed after the time limit
};

ChildOutcome RunChild(const std::vector<std::string>& argv, const std::filesystem::path& directory,
                      const std::filesystem::path& log, std::chrono::milliseconds time_limit);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_CHILD_PROCESS_H_
