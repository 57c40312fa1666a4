// What an interrupted program must undo: temporary paths it is writing and child processes it
// is waiting for. Library code registers them for as long as they exist (ScopedCleanupPath,
// ScopedCleanupChild); a program that handles SIGINT/SIGTERM (the natgrad CLI does) calls
// RunInterruptCleanup() from its signal-watching thread before it exits, so an interrupt
// leaves neither a temporary file nor a running child behind. Without such a program the
// registry costs a mutex and does nothing else.
#ifndef NATGRAD_IO_INTERRUPT_CLEANUP_H_
#define NATGRAD_IO_INTERRUPT_CLEANUP_H_

#include <sys/types.h>

#include <filesystem>
#include <mutex>

namespace natgrad {

// Held by code that moves a registered path (e.g. an atomic swap), so that the cleanup sees
// the path either before or after the move, never during it. Recursive: a registration may
// happen while it is held.
std::recursive_mutex& InterruptCleanupMutex();

// Kills (SIGKILL) and reaps every registered child, then removes every registered path
// (recursively). Takes InterruptCleanupMutex() and keeps it: the caller is about to exit.
void RunInterruptCleanup();

// Registers `path` for removal on interrupt while the object lives.
class ScopedCleanupPath {
 public:
  explicit ScopedCleanupPath(std::filesystem::path path);
  ~ScopedCleanupPath();
  ScopedCleanupPath(const ScopedCleanupPath&) = delete;
  ScopedCleanupPath& operator=(const ScopedCleanupPath&) = delete;

 private:
  int token_;
};

// Registers a child process to kill on interrupt while the object lives.
class ScopedCleanupChild {
 public:
  explicit ScopedCleanupChild(pid_t child);
  ~ScopedCleanupChild();
  ScopedCleanupChild(const ScopedCleanupChild&) = delete;
  ScopedCleanupChild& operator=(const ScopedCleanupChild&) = delete;

 private:
  int token_;
};

}  // namespace natgrad

#endif  // NATGRAD_IO_INTERRUPT_CLEANUP_H_
