#include "natgrad/experiments/footnote_two.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/math/angles.h"
#include "natgrad/model/three_state_chain.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad {

AngleSweep FootnoteTwoAngles(std::vector<int> samples, int repetitions, std::uint64_t seed) {
  for (int size : samples) {
    if (size < kFootnoteTwoEpisodeSteps) {
      throw std::invalid_argument("footnote 2 sizes must hold >= one episode of " +
                                  std::to_string(kFootnoteTwoEpisodeSteps) + " steps, got " +
                                  std::to_string(size));
    }
  }
  const FiniteMdp mdp = ThreeStateChain();
  const GibbsPolicy policy = ThreeStateChainPolicy(Eigen::Vector3d::Zero());
  const reference::EpisodicMdpReference episodic(mdp, policy, kFootnoteTwoEpisodeSteps - 1);
  const reference::FiniteMdpReference infinite(mdp, policy);
  const Eigen::VectorXd enac_target = episodic.EpisodicNacLimit();
  const Eigen::VectorXd nac_target = infinite.CompatibleWeights();
  const MdpSampler sampler(mdp, policy);
  return SweepAngles(
      {"reinforce", "gpomdp", "enac", "nac"},
      [&](int size, RandomSeed repetition) {
        RandomEngine engine = repetition.Engine();
        std::vector<EpisodeScores> batch;
        for (int e = 0; e < size / kFootnoteTwoEpisodeSteps; ++e) {
          batch.push_back(sampler.SampleEpisode(kFootnoteTwoEpisodeSteps - 1, mdp.gamma(), engine));
        }
        // NAC's critic on one continuing stream of the same number of transitions.
        LstdqCritic critic(3, 3, {.gamma = mdp.gamma(), .lambda = 0.5});
        Eigen::Index s = sampler.StartState(engine);
        for (int t = 0; t < size; ++t) {
          const MdpTransition tr = sampler.Step(s, engine);
          critic.Update(Eigen::VectorXd::Unit(3, tr.state), policy.Score(tr.state, tr.action),
                        tr.cost, Eigen::VectorXd::Unit(3, tr.next_state));
          s = tr.next_state;
        }
        return std::vector<double>{
            Angle(EstimateReinforce(batch, Baseline::kOptimal).gradient, episodic.Gradient()),
            Angle(EstimateGpomdp(batch, Baseline::kOptimal).gradient, episodic.Gradient()),
            MetricAngle(EstimateEpisodicNac(batch, mdp.gamma(), EnacBaseline::kConstant).w,
                        enac_target, episodic.EpisodicNacFisher()),
            MetricAngle(critic.w(), nac_target, infinite.Fisher())};
      },
      std::move(samples), repetitions, seed);
}

}  // namespace natgrad
