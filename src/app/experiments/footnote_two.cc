#include "app/experiments/footnote_two.h"

#include <utility>

#include "natgrad/estimators/gpomdp_stream.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/model/baxter_three_state.h"
#include "natgrad/reference/average_cost_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad::app {
namespace {

constexpr double kCriticLambda = 0.5;

}  // namespace

std::string GpomdpName(double beta) { return "gpomdp_beta_" + FormatNumber(beta); }

FootnoteTwo RunFootnoteTwo(std::vector<double> betas, std::vector<int> samples, int repetitions,
                           std::uint64_t seed) {
  const FiniteMdp mdp = BaxterThreeStateMdp();
  const GibbsPolicy policy = BaxterThreeStatePolicy(Eigen::Vector2d::Zero());
  const Eigen::Vector3d reward = BaxterThreeStateRewards();
  const reference::AverageCostMdpReference average(mdp, policy);
  const reference::FiniteMdpReference discounted(mdp, policy);
  const Eigen::VectorXd nac_target = discounted.CompatibleWeights();
  FootnoteTwo result{std::move(betas), {}, {}};
  std::vector<std::string> names;
  for (double beta : result.betas) {
    result.exact_degrees.push_back(
        Degrees(Angle(average.DiscountedTraceGradient(beta), average.Gradient())));
    names.push_back(GpomdpName(beta));
  }
  names.push_back("nac");
  const MdpSampler sampler(mdp, policy);
  const Eigen::Index states = mdp.state_count();
  result.sweep = SweepAngles(
      std::move(names),
      [&](int size, RandomSeed repetition) {
        RandomEngine engine = repetition.Engine();
        std::vector<GpomdpStream> gpomdp;
        for (double beta : result.betas) gpomdp.emplace_back(policy.ParameterCount(), beta);
        LstdqCritic critic(states, policy.ParameterCount(),
                           {.gamma = mdp.gamma(), .lambda = kCriticLambda});
        Eigen::Index s = sampler.StartState(engine);
        for (int t = 0; t < size; ++t) {
          const MdpTransition step = sampler.Step(s, engine);
          const Eigen::VectorXd score = policy.Score(s, step.action);
          const double cost = -reward(step.next_state);  // realised; its mean is step.cost
          for (GpomdpStream& g : gpomdp) g.Update(score, cost);
          critic.Update(Eigen::VectorXd::Unit(states, s), score, cost,
                        Eigen::VectorXd::Unit(states, step.next_state));
          s = step.next_state;
        }
        std::vector<double> angles;
        for (const GpomdpStream& g : gpomdp)
          angles.push_back(Angle(g.Gradient(), average.Gradient()));
        angles.push_back(MetricAngle(critic.w(), nac_target, discounted.Fisher()));
        return angles;
      },
      std::move(samples), repetitions, seed);
  return result;
}

}  // namespace natgrad::app
