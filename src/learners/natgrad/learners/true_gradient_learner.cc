#include "natgrad/learners/true_gradient_learner.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {
namespace {

constexpr int kMaxHalvings = 60;

}  // namespace

LearnerSummary RunTrueGradient(const LinearQuadraticSystem& system,
                               const GaussianLinearPolicy& initial, TrueGradient kind,
                               const StepRule& step, const std::vector<long long>& update_samples,
                               double seconds_per_sample) {
  // The reference of the current policy, built once per accepted policy.
  reference::DiscountedLqReference ref(system, initial);  // throws if J is infinite
  GaussianLinearPolicy policy = initial;
  Trace trace{{0, 0, 0.0, policy.Theta(), ref.J()}};
  long long stalled = 0;  // updates with no stable step
  for (std::size_t k = 0; k < update_samples.size(); ++k) {
    if (update_samples[k] < trace.back().samples) {
      throw std::invalid_argument("update sample counts must not decrease");
    }
    const Eigen::VectorXd direction =
        kind == TrueGradient::kVanilla ? ref.Gradient() : ref.NaturalGradient();
    Eigen::VectorXd delta = StepFor(step, policy, direction, ref.Fisher());
    bool stepped = false;
    for (int halving = 0; halving <= kMaxHalvings && !stepped; ++halving, delta /= 2.0) {
      GaussianLinearPolicy next = GaussianLinearPolicy::FromTheta(
          policy.Theta() - delta, system.state_dim(), system.action_dim(), policy.sigma_min());
      if (DiscountedCostExists(system, next)) {
        ref = reference::DiscountedLqReference(system, next);
        policy = std::move(next);
        stepped = true;
      }
    }
    stalled += stepped ? 0 : 1;
    trace.push_back({static_cast<long long>(k + 1), update_samples[k],
                     static_cast<double>(update_samples[k]) * seconds_per_sample, policy.Theta(),
                     ref.J()});
  }
  const std::string name =
      kind == TrueGradient::kVanilla ? "true vanilla gradient" : "true natural gradient";
  return SummariseRun(name, system, policy, std::move(trace),
                      stalled == 0 ? ""
                                   : std::to_string(stalled) + " updates found no stable step in " +
                                         std::to_string(kMaxHalvings) + " halvings");
}

}  // namespace natgrad
