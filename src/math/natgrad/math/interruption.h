// How a host abandons one of natgrad's long computations. The Python module installs a poll
// that raises KeyboardInterrupt (by throwing) when Ctrl-C is pending; the long serial loops —
// a reference's recursion over N steps, a horizon's step moments — call PollInterruption once
// a step. Without a poll (the CLI, whose signal handler ends the process) that is one atomic
// load; a poll throttles itself (the Python one looks at the signals every 10 ms).
#ifndef NATGRAD_MATH_INTERRUPTION_H_
#define NATGRAD_MATH_INTERRUPTION_H_

namespace natgrad {

using InterruptionPoll = void (*)();

// Installs `poll` (nullptr: none) for every thread.
void SetInterruptionPoll(InterruptionPoll poll) noexcept;

// Calls the installed poll, which may throw. Serial code only: an exception must not leave an
// OpenMP region.
void PollInterruption();

}  // namespace natgrad

#endif  // NATGRAD_MATH_INTERRUPTION_H_
