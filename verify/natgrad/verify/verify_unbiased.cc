#include "natgrad/verify/verify_unbiased.h"

#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad::verify {

std::vector<std::string> ThetaLabels(const GaussianLinearPolicy& policy) {
  std::vector<std::string> labels;
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    for (Eigen::Index j = 0; j < policy.state_dim(); ++j) {
      labels.push_back("K[" + std::to_string(i) + "][" + std::to_string(j) + "]");
    }
  }
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    labels.push_back("eta[" + std::to_string(i) + "]");
  }
  return labels;
}

VerdictReport VerifyUnbiased(const EpisodicGradientEstimator& estimator,
                             const EpisodicLqProblem& p, const VerdictOptions& o) {
  const reference::FiniteHorizonLqReference reference(p.system, p.policy, p.horizon);
  const EpisodeSampler sampler(p.system, p.policy);
  return VerifyMean(
      [&](std::uint64_t first_stream, int episodes) {
        std::vector<Episode> batch;
        for (int e = 0; e < episodes; ++e) {
          RandomEngine engine = RandomStream(o.seed, first_stream + static_cast<std::uint64_t>(e));
          batch.push_back(sampler.Sample(p.horizon, engine));
        }
        return estimator(batch, p.policy, p.system.gamma());
      },
      reference.Gradient(), ThetaLabels(p.policy), o);
}

VerdictReport VerifyUnbiased(const ScoredGradientEstimator& estimator,
                             const EpisodicMdpProblem& p, const VerdictOptions& o) {
  const reference::EpisodicMdpReference reference(p.mdp, p.policy, p.horizon);
  const MdpSampler sampler(p.mdp, p.policy);
  std::vector<std::string> labels;
  for (Eigen::Index k = 0; k < p.policy.ParameterCount(); ++k) {
    labels.push_back("theta[" + std::to_string(k) + "]");
  }
  return VerifyMean(
      [&](std::uint64_t first_stream, int episodes) {
        std::vector<EpisodeScores> batch;
        for (int e = 0; e < episodes; ++e) {
          RandomEngine engine = RandomStream(o.seed, first_stream + static_cast<std::uint64_t>(e));
          batch.push_back(sampler.SampleEpisode(p.horizon, p.mdp.gamma(), engine));
        }
        return estimator(batch);
      },
      reference.Gradient(), std::move(labels), o);
}

}  // namespace natgrad::verify
