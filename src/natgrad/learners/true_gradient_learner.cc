#include "natgrad/learners/true_gradient_learner.h"

#include <cmath>
#include <stdexcept>

#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {
namespace {

constexpr int kMaxHalvings = 60;

}  // namespace

Trace RunTrueGradient(const LinearQuadraticSystem& system, const GaussianLinearPolicy& initial,
                      TrueGradient kind, const StepRule& step,
                      const std::vector<long long>& update_samples, double seconds_per_sample) {
  GaussianLinearPolicy policy = initial;
  double J = reference::DiscountedLqReference(system, policy).J();  // throws if J is infinite
  Trace trace{{0, 0, 0.0, policy.Theta(), J}};
  for (std::size_t k = 0; k < update_samples.size(); ++k) {
    if (update_samples[k] < trace.back().samples) {
      throw std::invalid_argument("update sample counts must not decrease");
    }
    const reference::DiscountedLqReference ref(system, policy);
    const Eigen::VectorXd direction =
        kind == TrueGradient::kVanilla ? ref.Gradient() : ref.NaturalGradient();
    Eigen::VectorXd delta = StepFor(step, policy, direction, ref.Fisher());
    for (int halving = 0; halving <= kMaxHalvings; ++halving, delta /= 2.0) {
      const GaussianLinearPolicy next = GaussianLinearPolicy::FromTheta(
          policy.Theta() - delta, system.state_dim(), system.action_dim(), policy.sigma_min());
      const double next_J = ClosedFormCostOrInfinity(system, next);
      if (std::isfinite(next_J)) {
        policy = next;
        J = next_J;
        break;
      }
    }
    trace.push_back({static_cast<long long>(k + 1), update_samples[k],
                     static_cast<double>(update_samples[k]) * seconds_per_sample, policy.Theta(),
                     J});
  }
  return trace;
}

}  // namespace natgrad
