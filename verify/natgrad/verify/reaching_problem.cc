#include "natgrad/verify/reaching_problem.h"

#include <memory>

#include "natgrad/reference/open_loop_lq_reference.h"

namespace natgrad::verify {

Problem ReachingProblem(const ReachingTask& task, const Eigen::VectorXd& w) {
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd natural = ref.NaturalGradient(w);  // checks w's size
  auto shared = std::make_shared<const ReachingTask>(task);
  return Problem("movement-primitive reaching task, " + std::to_string(w.size()) + " weights",
                 IndexLabels("w", w.size()),
                 {.gradient = ref.Gradient(w),
                  .fisher = ref.Fisher(),
                  .natural_gradient = natural,
                  .episodic_nac_limit = natural,
                  .truncation_bias = {}},
                 [shared, w](RandomSeed first, int count) {
                   EpisodeBatch batch;
                   batch.gamma = 1.0;
                   for (int e = 0; e < count; ++e) {
                     RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
                     batch.scored.push_back(shared->Sample(w, engine).scored);
                   }
                   return batch;
                 });
}

}  // namespace natgrad::verify
