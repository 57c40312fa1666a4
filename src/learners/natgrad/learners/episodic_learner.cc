#include "natgrad/learners/episodic_learner.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "natgrad/estimators/all_action.h"
#include "natgrad/estimators/score_sums.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/rollout/episode.h"

namespace natgrad {

void EpisodicOptions::Validate() const {
  RequireOptionAtLeast("horizon", horizon, 0);
  RequireOptionAtLeast("episodes_per_update", episodes_per_update, 2);
  RequireOptionAtLeast("updates", updates, 0);
  RequireOptionIn("beta", beta, 0.0, 1.0);
  ValidateMember("step", [&] { step.Validate(); });
  RequireOptionPositive("seconds_per_step", seconds_per_step);
}

LearnerSummary RunEpisodic(const LinearQuadraticSystem& system, const GaussianLinearPolicy& initial,
                           EpisodicMethod method, const EpisodicOptions& options, RandomSeed seed) {
  options.Validate();
  GaussianLinearPolicy policy = initial;
  EpisodicDirection directions(method, policy.ParameterCount(), options.enac_baseline,
                               options.beta);
  const long long steps_per_episode = options.horizon + 1;
  Trace trace{{0, 0, 0.0, policy.Theta(), ClosedFormCost(system, policy)}};
  const RandomSeed episode_streams = seed.Substream(0);
  std::uint64_t episode_index = 0;
  for (int update = 1; update <= options.updates; ++update) {
    const EpisodeSampler sampler(system, policy);
    std::vector<Episode> episodes;
    for (int e = 0; e < options.episodes_per_update; ++e) {
      RandomEngine engine = episode_streams.Offset(episode_index++).Engine();
      episodes.push_back(sampler.Sample(options.horizon, engine));
    }
    const Eigen::VectorXd direction =
        directions.Next(ScoreEpisodes(episodes, policy, system.gamma()), system.gamma());
    const Eigen::MatrixXd fisher = AllActionFisher(episodes, policy, system.gamma());
    policy = GaussianLinearPolicy::FromTheta(
        policy.Theta() - StepFor(options.step, policy, direction, fisher), system.state_dim(),
        system.action_dim(), policy.sigma_min());
    const long long samples = static_cast<long long>(episode_index) * steps_per_episode;
    trace.push_back({update, samples, static_cast<double>(samples) * options.seconds_per_step,
                     policy.Theta(), ClosedFormCost(system, policy)});
  }
  const char* name = method == EpisodicMethod::kEnac        ? "eNAC"
                     : method == EpisodicMethod::kReinforce ? "REINFORCE"
                                                            : "GPOMDP";
  return SummariseRun(name, system, policy, std::move(trace));
}

}  // namespace natgrad
