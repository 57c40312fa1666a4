#include "natgrad/math/interruption.h"

#include <atomic>

namespace natgrad {
namespace {

std::atomic<InterruptionPoll> installed_poll{nullptr};

}  // namespace

void SetInterruptionPoll(InterruptionPoll poll) noexcept { installed_poll.store(poll); }

void PollInterruption() {
  if (const InterruptionPoll poll = installed_poll.load(std::memory_order_relaxed)) poll();
}

}  // namespace natgrad
