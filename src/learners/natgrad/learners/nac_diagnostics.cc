#include "natgrad/learners/nac_diagnostics.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/math/angles.h"
#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {

std::vector<std::optional<Eigen::VectorXd>> FrozenCriticWeights(
    const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
    TransitionStream::Region inside, double lambda, const std::vector<long long>& checkpoints,
    RandomSeed seed) {
  for (std::size_t i = 0; i < checkpoints.size(); ++i) {
    if (checkpoints[i] < 1 || (i > 0 && checkpoints[i] <= checkpoints[i - 1])) {
      throw std::invalid_argument("critic checkpoints must be positive and increasing, got " +
                                  std::to_string(checkpoints[i]) + " at position " +
                                  std::to_string(i));
    }
  }
  LstdqCritic critic(QuadraticFeatureCount(system.state_dim()), policy.ParameterCount(),
                     {.gamma = system.gamma(), .lambda = lambda});
  TransitionStream stream(system, std::move(inside), seed);
  std::vector<std::optional<Eigen::VectorXd>> weights;
  for (const long long checkpoint : checkpoints) {
    while (stream.steps() < checkpoint) UpdateCritic(critic, policy, stream.Next(policy));
    weights.push_back(critic.solved() ? std::optional<Eigen::VectorXd>(critic.w()) : std::nullopt);
  }
  return weights;
}

std::vector<std::optional<double>> FrozenCriticAngles(const LinearQuadraticSystem& system,
                                                      const GaussianLinearPolicy& policy,
                                                      TransitionStream::Region inside,
                                                      double lambda,
                                                      const std::vector<long long>& checkpoints,
                                                      RandomSeed seed) {
  const reference::DiscountedLqReference ref(system, policy);
  const Eigen::VectorXd exact = ref.CompatibleWeights();
  std::vector<std::optional<double>> angles;
  for (const auto& w :
       FrozenCriticWeights(system, policy, std::move(inside), lambda, checkpoints, seed)) {
    angles.push_back(w ? std::optional<double>(MetricAngle(*w, exact, ref.Fisher()))
                       : std::nullopt);
  }
  return angles;
}

std::vector<NaturalStepComparison> CompareWithNaturalSteps(const LinearQuadraticSystem& system,
                                                           const Trace& trace, double sigma_min) {
  const Eigen::Index gains = system.action_dim() * system.state_dim();
  std::vector<NaturalStepComparison> steps;
  for (std::size_t k = 0; k + 1 < trace.size(); ++k) {
    const Eigen::VectorXd step = (trace[k + 1].theta - trace[k].theta).head(gains);
    if (!trace[k].J || step.norm() == 0.0) continue;
    const reference::DiscountedLqReference ref(
        system, GaussianLinearPolicy::FromTheta(trace[k].theta, system.state_dim(),
                                                system.action_dim(), sigma_min));
    const Eigen::MatrixXd F = ref.Fisher().topLeftCorner(gains, gains);
    const Eigen::VectorXd descent = -ref.NaturalGradient().head(gains);
    steps.push_back({MetricAngle(step, descent, F), std::sqrt(step.dot(F * step))});
  }
  return steps;
}

}  // namespace natgrad
