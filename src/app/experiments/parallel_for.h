// The experiments' one parallel loop: body(i) for i = 0 … count − 1 on OpenMP's threads
// (dynamic schedule). Each call must depend on i alone and write only its own slot, so the
// result does not depend on the thread count. An exception cannot leave an OpenMP loop: each
// index's is kept, and the lowest index's is rethrown after the loop.
#ifndef NATGRAD_APP_EXPERIMENTS_PARALLEL_FOR_H_
#define NATGRAD_APP_EXPERIMENTS_PARALLEL_FOR_H_

#include <exception>
#include <vector>

namespace natgrad::app {

template <typename Body>
void ParallelFor(int count, const Body& body) {
  std::vector<std::exception_ptr> errors(count > 0 ? count : 0);
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < count; ++i) {
    try {
      body(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_PARALLEL_FOR_H_
