#include "natgrad/learners/nac_learner.h"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/estimators/all_action.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/learners/angle_window.h"
#include "natgrad/math/option_checks.h"

namespace natgrad {

void UpdateCritic(LstdqCritic& critic, const GaussianLinearPolicy& policy, const Transition& t) {
  critic.Update(QuadraticFeatures(t.x), policy.Score(t.x, t.u), t.cost,
                QuadraticFeatures(t.x_next));
  if (t.reset) critic.ResetTrace();
}

void NacOptions::Validate() const {
  RequireOptionIn("lambda", lambda, 0.0, 1.0);
  RequireOptionIn("beta", beta, 0.0, 1.0);
  RequireOptionPositive("epsilon", epsilon);
  RequireOptionAtLeast("window", window, 0);
  RequireOptionAtLeast("min_transitions", min_transitions, 1);
  RequireOptionAtLeast("max_transitions", max_transitions, 0);
  ValidateMember("step", [&] { step.Validate(); });
  RequireOptionPositive("seconds_per_transition", seconds_per_transition);
}

LearnerSummary RunNac(const LinearQuadraticSystem& system, const GaussianLinearPolicy& initial,
                      TransitionStream::Region inside, const NacOptions& options, RandomSeed seed) {
  options.Validate();
  const Eigen::Index n = system.state_dim();
  LstdqCritic critic(QuadraticFeatureCount(n), initial.ParameterCount(),
                     {.gamma = system.gamma(), .lambda = options.lambda});
  AngleWindow window(options.window, options.epsilon);
  TransitionStream stream(system, std::move(inside), seed);
  GaussianLinearPolicy policy = initial;
  std::vector<Eigen::VectorXd> states;  // visited since the last update, for F̂
  Eigen::VectorXd w;

  Trace trace;
  const auto record = [&](long long update) {
    trace.push_back({update, stream.steps(),
                     static_cast<double>(stream.steps()) * options.seconds_per_transition,
                     policy.Theta(), ClosedFormCost(system, policy)});
  };
  record(0);
  long long update = 0;
  while (stream.steps() < options.max_transitions) {
    const Transition t = stream.Next(policy);
    UpdateCritic(critic, policy, t);
    states.push_back(t.x);
    w = critic.w();
    if (!window.Converged(w) || static_cast<int>(states.size()) < options.min_transitions) {
      continue;
    }
    const Eigen::MatrixXd fisher =
        AllActionFisher(states, Eigen::VectorXd::Ones(states.size()), policy);
    policy =
        GaussianLinearPolicy::FromTheta(policy.Theta() - StepFor(options.step, policy, w, fisher),
                                        n, system.action_dim(), policy.sigma_min());
    critic.Forget(options.beta);
    window.Clear();
    states.clear();
    record(++update);
  }
  LearnerSummary summary = SummariseRun("NAC", system, policy, std::move(trace),
                                        std::to_string(stream.resets()) + " resets");
  summary.resets = stream.resets();
  return summary;
}

}  // namespace natgrad
