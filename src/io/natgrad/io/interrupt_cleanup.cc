#include "natgrad/io/interrupt_cleanup.h"

#include <signal.h>
#include <sys/wait.h>

#include <map>
#include <system_error>

namespace natgrad {
namespace {

struct Registry {
  int next_token = 0;
  std::map<int, std::filesystem::path> paths;
  std::map<int, pid_t> children;
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

std::recursive_mutex& InterruptCleanupMutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

void RunInterruptCleanup() {
  InterruptCleanupMutex().lock();  // never unlocked: the program exits next
  Registry& r = TheRegistry();
  for (const auto& [token, child] : r.children) {
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
  }
  for (const auto& [token, path] : r.paths) {
    // Renamed first, so that a thread still writing by the old name cannot add entries
    // while the tree is removed.
    std::error_code error;
    std::filesystem::path doomed = path;
    doomed += ".interrupted";
    std::filesystem::rename(path, doomed, error);
    std::filesystem::remove_all(error ? path : doomed, error);
  }
}

ScopedCleanupPath::ScopedCleanupPath(std::filesystem::path path) {
  const std::lock_guard lock(InterruptCleanupMutex());
  token_ = TheRegistry().next_token++;
  TheRegistry().paths.emplace(token_, std::move(path));
}

ScopedCleanupPath::~ScopedCleanupPath() {
  const std::lock_guard lock(InterruptCleanupMutex());
  TheRegistry().paths.erase(token_);
}

ScopedCleanupChild::ScopedCleanupChild(pid_t child) {
  const std::lock_guard lock(InterruptCleanupMutex());
  token_ = TheRegistry().next_token++;
  TheRegistry().children.emplace(token_, child);
}

ScopedCleanupChild::~ScopedCleanupChild() {
  const std::lock_guard lock(InterruptCleanupMutex());
  TheRegistry().children.erase(token_);
}

}  // namespace natgrad
