#include "natgrad/report/footnote_two_section.h"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/math/angles.h"
#include "natgrad/model/three_state_chain.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad::report {
namespace {

constexpr int kEpisodeSteps = 50;
constexpr const char* kNames[] = {"REINFORCE", "GPOMDP", "eNAC", "NAC (LSTD-Q(0.5))"};
constexpr const char* kKeys[] = {"reinforce", "gpomdp", "enac", "nac"};

}  // namespace

ReportSection FootnoteTwoSection(const ReportOptions& options) {
  const FiniteMdp mdp = ThreeStateChain();
  const GibbsPolicy policy = ThreeStateChainPolicy(Eigen::Vector3d::Zero());
  const reference::EpisodicMdpReference episodic(mdp, policy, kEpisodeSteps - 1);
  const reference::FiniteMdpReference infinite(mdp, policy);
  const Eigen::VectorXd enac_target = episodic.EpisodicNacLimit();
  const Eigen::VectorXd nac_target = infinite.CompatibleWeights();
  const MdpSampler sampler(mdp, policy);
  const std::vector<int> samples =
      options.quick ? std::vector<int>{100, 1000}
                    : std::vector<int>{100, 200, 500, 1000, 2000, 5000, 10000, 20000};
  const int repetitions = options.quick ? 5 : 51;
  DataTable table{
      "footnote2_angles", {"samples", "reinforce_deg", "gpomdp_deg", "enac_deg", "nac_deg"}, {}, 0};
  table.rows.assign(samples.size(), std::vector<double>(5, 0.0));
#pragma omp parallel for schedule(dynamic)
  for (std::size_t i = 0; i < samples.size(); ++i) {
    std::array<std::vector<double>, 4> angles;
    for (int r = 0; r < repetitions; ++r) {
      const std::uint64_t run = static_cast<std::uint64_t>(i) * repetitions + r;
      RandomEngine engine = RandomStream(options.seed, run);
      std::vector<EpisodeScores> batch;
      for (int e = 0; e < samples[i] / kEpisodeSteps; ++e) {
        batch.push_back(sampler.SampleEpisode(kEpisodeSteps - 1, mdp.gamma(), engine));
      }
      angles[0].push_back(Degrees(
          Angle(EstimateReinforce(batch, Baseline::kOptimal).gradient, episodic.Gradient())));
      angles[1].push_back(
          Degrees(Angle(EstimateGpomdp(batch, Baseline::kOptimal).gradient, episodic.Gradient())));
      angles[2].push_back(
          Degrees(MetricAngle(EstimateEpisodicNac(batch, mdp.gamma(), EnacBaseline::kConstant).w,
                              enac_target, episodic.EpisodicNacFisher())));
      // NAC's critic on one continuing stream of the same number of transitions.
      LstdqCritic critic(3, 3, {.gamma = mdp.gamma(), .lambda = 0.5});
      Eigen::Index s = sampler.StartState(engine);
      for (int t = 0; t < samples[i]; ++t) {
        const MdpTransition tr = sampler.Step(s, engine);
        critic.Update(Eigen::VectorXd::Unit(3, tr.state), policy.Score(tr.state, tr.action),
                      tr.cost, Eigen::VectorXd::Unit(3, tr.next_state));
        s = tr.next_state;
      }
      angles[3].push_back(Degrees(MetricAngle(critic.w(), nac_target, infinite.Fisher())));
    }
    table.rows[i][0] = samples[i];
    for (int k = 0; k < 4; ++k) table.rows[i][k + 1] = Quartiles(angles[k])[1];
  }
  ReportSection s;
  s.id = "footnote2";
  s.title = "Footnote 2: samples to come within 45° on a three-state MDP";
  HtmlTable t{{"estimator", "samples for a median angle ≤ 45°", "paper (footnote 2)"}, {}};
  for (int k = 0; k < 4; ++k) {
    const std::optional<double> needed = FirstRowAtMost(table, k + 1, 45.0);
    if (needed) s.headline[std::string(kKeys[k]) + "_samples_to_45deg"] = *needed;
    t.rows.push_back({kNames[k],
                      needed ? std::to_string(static_cast<int>(*needed))
                             : "more than " + std::to_string(samples.back()),
                      k == 0 ? "about 1000 (Baxter et al.'s policy-gradient estimate)"
                             : (k == 3 ? "Gullapalli's estimator: fewer than 20" : "-")});
  }
  s.tables.push_back(std::move(t));
  s.data.push_back(std::move(table));
  s.text =
      "<p>ThreeStateChain(): three states in a row, actions right/left succeed with "
      "probability 0.8, cost 1 per step outside the last state, &gamma; = 0.95, the "
      "uniformly random Gibbs policy; a chain of that kind, not the exact MDP of Baxter et "
      "al. Samples are transitions: episodes of 50 steps for REINFORCE, GPOMDP and eNAC, "
      "one continuing stream for NAC's LSTD-Q(0.5) critic. Median over " +
      std::to_string(repetitions) +
      " repetitions per size; targets and metrics as in the "
      "estimator-quality section.</p>";
  s.figures.push_back(
      {"footnote2_angles",
       "Median angle to the exact target against samples on the three-state chain; dotted: "
       "45&deg;.",
       "set datafile separator ','\nset key outside right\nset logscale x\n"
       "set xlabel 'samples (transitions)'\nset ylabel 'angle (degrees)'\nset yrange [0:100]\n"
       "plot 'footnote2_angles.csv' skip 1 using 1:2 with linespoints lw 2 title 'REINFORCE', "
       "'' skip 1 using 1:3 with linespoints lw 2 title 'GPOMDP', "
       "'' skip 1 using 1:4 with linespoints lw 2 title 'eNAC', "
       "'' skip 1 using 1:5 with linespoints lw 2 title 'NAC critic', "
       "45 with lines dt 3 lc rgb 'gray' notitle\n"});
  return s;
}

}  // namespace natgrad::report
