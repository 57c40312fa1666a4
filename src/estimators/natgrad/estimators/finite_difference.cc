#include "natgrad/estimators/finite_difference.h"

#include <stdexcept>
#include <string>

#include "natgrad/math/option_checks.h"
#include "natgrad/rollout/episode.h"

namespace natgrad {

void FiniteDifferenceOptions::Validate() const {
  RequireOptionAtLeast("perturbations", perturbations, 1);
  RequireOptionPositive("step", step);
  RequireOptionAtLeast("horizon", horizon, 0);
}

GradientEstimate EstimateFiniteDifference(const LinearQuadraticSystem& system,
                                          const GaussianLinearPolicy& policy,
                                          const FiniteDifferenceOptions& options,
                                          RandomEngine& engine) {
  options.Validate();
  const Eigen::Index p = policy.ParameterCount();
  RequireOptionAtLeast("perturbations", options.perturbations, p);  // one per parameter
  const Eigen::VectorXd theta = policy.Theta();
  const auto at = [&](const Eigen::VectorXd& t) {
    return GaussianLinearPolicy::FromTheta(t, policy.state_dim(), policy.action_dim(),
                                           policy.sigma_min());
  };
  Eigen::MatrixXd perturbations(options.perturbations, p);
  Eigen::VectorXd half_differences(options.perturbations);
  for (int i = 0; i < options.perturbations; ++i) {
    const Eigen::VectorXd delta = options.step * StandardNormalVector(p, engine);
    RandomEngine replay = engine;  // the θ − δθ episode replays the θ + δθ episode's noise
    const double plus = EpisodeSampler(system, at(theta + delta))
                            .Sample(options.horizon, engine)
                            .DiscountedCost(system.gamma());
    const double minus = EpisodeSampler(system, at(theta - delta))
                             .Sample(options.horizon, replay)
                             .DiscountedCost(system.gamma());
    perturbations.row(i) = delta.transpose();
    half_differences(i) = 0.5 * (plus - minus);
  }
  const RegularisedSolution solution = RegularisedSolve(perturbations, half_differences);
  return {solution.x,
          {.samples = 2 * options.perturbations,
           .condition_number = solution.condition_number,
           .regularisation = solution.regularisation}};
}

}  // namespace natgrad
