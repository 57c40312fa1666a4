#include "natgrad/reference/lq_step_moments.h"

#include <stdexcept>
#include <string>

#include "natgrad/math/interruption.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"

namespace natgrad::reference {

std::vector<StepMoments> LqStepMoments(const LinearQuadraticSystem& system,
                                       const LqPolicyCoordinates& policy, int horizon) {
  if (horizon < 0 || horizon > FiniteHorizonLqReference::kMostHorizon) {
    throw std::invalid_argument("horizon N must lie in [0, " +
                                std::to_string(FiniteHorizonLqReference::kMostHorizon) + "], got " +
                                std::to_string(horizon));
  }
  const ClosedLoop loop = policy.Loop(system);
  std::vector<StepMoments> steps;
  steps.reserve(static_cast<std::size_t>(horizon) + 1);
  Eigen::VectorXd mean = system.mu0();
  Eigen::MatrixXd X = loop.initial_moment;
  for (int t = 0; t <= horizon; ++t) {
    PollInterruption();
    steps.push_back({mean, X, loop.ExpectedCost(X)});
    mean = loop.A_K * mean;
    X = loop.NextMoment(X);
  }
  return steps;
}

}  // namespace natgrad::reference
