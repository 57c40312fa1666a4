// The sampler check on a finite MDP, on a simulator written by hand (not natgrad's MdpSampler):
// the model's own episodes pass (and MdpSampler's); a wrong start distribution, costs reported
// one step late, transitions that slip (stay put a fifth of the time) and the policy at another
// θ fail. The exact step distributions agree with the episodic reference. Verdicts at δ = 10 %,
// α = 1e-4 each (as the other verdict tests).
#include <algorithm>
#include <string>
#include <vector>

#include <boost/random/uniform_01.hpp>
#include <gtest/gtest.h>

#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/mdp_step_distributions.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/verify/sampler_check.h"
#include "natgrad/verify/seed.h"
#include "support/refusal.h"
#include "support/ten_state_mdp.h"

namespace natgrad::verify {
namespace mdp_sampler_check_test {

constexpr double kRoundOff = 1e-12;  // two sums of the same O(N·S²) recursion
constexpr int kHorizon = 6;

// The first index whose running sum of `weights` exceeds u (the last for u at the total).
Eigen::Index Draw(const Eigen::VectorXd& weights, double u) {
  double running = 0.0;
  for (Eigen::Index i = 0; i < weights.size(); ++i) {
    running += weights(i);
    if (u < running) return i;
  }
  return weights.size() - 1;
}

// A user's simulator of the model, with the bugs as switches. An episode ends at a terminal
// state (T costs, the states s_0 … s_T).
struct HandMdpSimulator {
  FiniteMdp mdp;
  GibbsPolicy policy;
  bool uniform_start = false;  // bug: s_0 uniform instead of p(s_0)
  bool late_cost = false;      // bug: c_t reported as the cost of step t + 1
  double slip = 0.0;           // bug: with this probability the state stays put
  bool reset = false;          // bug: at a terminal state the episode restarts from p(s_0)

  std::vector<Episode> operator()(RandomSeed first, int count) const {
    const Eigen::Index S = mdp.state_count();
    boost::random::uniform_01<double> uniform;
    std::vector<Episode> episodes;
    for (int e = 0; e < count; ++e) {
      RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
      Eigen::Index s = uniform_start ? Draw(Eigen::VectorXd::Constant(S, 1.0 / S), uniform(engine))
                                     : Draw(mdp.start(), uniform(engine));
      Episode episode;
      std::vector<double> costs;
      for (int t = 0; t <= kHorizon + 1; ++t) {
        if (mdp.terminal(s) && !reset) break;
        if (mdp.terminal(s)) s = Draw(mdp.start(), uniform(engine));
        const Eigen::Index a = Draw(policy.Probabilities(s), uniform(engine));
        episode.states.push_back(Eigen::VectorXd::Constant(1, static_cast<double>(s)));
        episode.actions.push_back(Eigen::VectorXd::Constant(1, static_cast<double>(a)));
        costs.push_back(mdp.costs()(s, a));
        const Eigen::VectorXd row = Eigen::MatrixXd(mdp.P(a)).row(s).transpose();
        const Eigen::Index next = Draw(row, uniform(engine));
        s = uniform(engine) < slip ? s : next;
      }
      const std::size_t first_cost = late_cost ? 1 : 0;
      const std::size_t count = std::min<std::size_t>(kHorizon + 1, costs.size() - first_cost);
      if (count < kHorizon + 1) {  // ended at s_T
        episode.states.push_back(Eigen::VectorXd::Constant(1, static_cast<double>(s)));
      }
      episode.costs.assign(costs.begin() + first_cost, costs.begin() + first_cost + count);
      episodes.push_back(std::move(episode));
    }
    return episodes;
  }
};

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.seed = SeedFromEnvironment(15);
  return o;
}

HandMdpSimulator Model() {
  const RandomMdp r = testing::TenStateMdp();
  return {r.mdp, r.policy};
}

VerdictReport Check(const HandMdpSimulator& simulator) {
  return VerifyMdpSampler(simulator, simulator.mdp, simulator.policy, kHorizon, Options());
}

TEST(MdpStepDistributions, SumToTheEpisodicReference) {
  const HandMdpSimulator m = Model();
  const std::vector<reference::StepDistribution> steps =
      reference::MdpStepDistributions(m.mdp, m.policy, kHorizon);
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(kHorizon) + 1);
  double J = 0.0, discount = 1.0;
  for (const reference::StepDistribution& step : steps) {
    EXPECT_NEAR(step.state.sum(), 1.0, kRoundOff);
    EXPECT_GE(step.state.minCoeff(), 0.0);
    J += discount * step.expected_cost;
    discount *= m.mdp.gamma();
  }
  const reference::EpisodicMdpReference ref(m.mdp, m.policy, kHorizon);
  EXPECT_NEAR(J, ref.J(), kRoundOff * ref.J());
}

TEST(MdpSamplerCheck, TheModelsOwnEpisodesPass) {
  const VerdictReport report = Check(Model());
  EXPECT_EQ(report.verdict, Verdict::kPass) << report.Describe();
  EXPECT_EQ(report.labels.back(), "E[c_6]");
  // natgrad's own sampler is another simulator of the same model.
  const HandMdpSimulator m = Model();
  const MdpSampler sampler(m.mdp, m.policy);
  const EpisodeDraw natgrads = [&](RandomSeed first, int count) {
    std::vector<Episode> episodes(static_cast<std::size_t>(count));
    for (int e = 0; e < count; ++e) {
      RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
      (void)sampler.SampleEpisode(kHorizon, m.mdp.gamma(), engine,
                                  &episodes[static_cast<std::size_t>(e)]);
    }
    return episodes;
  };
  const VerdictReport own = VerifyMdpSampler(natgrads, m.mdp, m.policy, kHorizon, Options());
  EXPECT_EQ(own.verdict, Verdict::kPass) << own.Describe();
}

TEST(MdpSamplerCheck, RealisticSimulatorBugsFail) {
  HandMdpSimulator start = Model(), late = Model(), slipping = Model(), other = Model();
  start.uniform_start = true;
  late.late_cost = true;
  slipping.slip = 0.2;
  // Provenance: the policy at θ + 0.5 in every entry, the model's at θ.
  other.policy = other.policy.WithTheta(other.policy.theta().array() + 0.5);
  for (const HandMdpSimulator& bug : {start, late, slipping}) {
    const VerdictReport report = Check(bug);
    EXPECT_EQ(report.verdict, Verdict::kFail) << report.Describe();
  }
  const VerdictReport off =
      VerifyMdpSampler(other, Model().mdp, Model().policy, kHorizon, Options());
  EXPECT_EQ(off.verdict, Verdict::kFail) << off.Describe();
}

TEST(MdpSamplerCheck, ListsTheStatesThePilotCanSeeVary) {
  // Ten states: every state of probability in [q, 1 − q], q = 20/(200·10) = 0.01, but the
  // likeliest gets its own entry at each step; none is left over for "other".
  const HandMdpSimulator m = Model();
  const VerdictReport report = Check(m);
  const std::vector<reference::StepDistribution> exact =
      reference::MdpStepDistributions(m.mdp, m.policy, kHorizon);
  std::size_t frequencies = 0;
  for (const reference::StepDistribution& step : exact) {
    frequencies += static_cast<std::size_t>(
                       (step.state.array() >= 0.01 && step.state.array() <= 0.99).count()) -
                   1;
  }
  EXPECT_EQ(report.labels.size(), frequencies + kHorizon + 1);
  EXPECT_EQ(DefaultMdpCheckedSteps(100, 10), (std::vector<int>{0, 1, 2, 4, 8, 16, 32, 64, 100}));
  EXPECT_EQ(DefaultMdpCheckedSteps(3, 10), (std::vector<int>{0, 1, 2, 3}));
}

TEST(MdpSamplerCheck, RefusesEpisodesThatDoNotFitNamingTheRule) {
  const HandMdpSimulator m = Model();
  const EpisodeDraw not_an_index = [&](RandomSeed first, int count) {
    std::vector<Episode> episodes = m(first, count);
    episodes[1].states[2] = Eigen::VectorXd::Constant(1, 2.5);
    return episodes;
  };
  EXPECT_EQ(testing::RefusalOf([&] {
              (void)VerifyMdpSampler(not_an_index, m.mdp, m.policy, kHorizon, Options());
            }),
            "the sampler's episode 1 of the batch at stream 0: a state must be one index in "
            "[0, 9] (a 1-vector), got [2.5]");
}

TEST(MdpSamplerCheck, EpisodesThatEndAtTerminalStatesPassAndOnesThatRestartFail) {
  // The ten-state MDP with 8 and 9 terminal: an ended episode counts as staying at s_T at no
  // cost. The bug: a simulator that restarts at a terminal state (an automatic reset) pays on.
  const RandomMdp r = testing::TenStateMdp(0.9, 2);
  HandMdpSimulator ending{r.mdp, r.policy}, restarting{r.mdp, r.policy};
  restarting.reset = true;
  const VerdictReport own = Check(ending);
  EXPECT_EQ(own.verdict, Verdict::kPass) << own.Describe();
  const VerdictReport bug = Check(restarting);
  EXPECT_EQ(bug.verdict, Verdict::kFail) << bug.Describe();
  const EpisodeDraw cut_short = [&](RandomSeed first, int count) {
    std::vector<Episode> episodes = ending(first, count);
    const auto index = [](double s) { return Eigen::VectorXd::Constant(1, s); };
    episodes[0] = {{index(0), index(1), index(4)}, {index(0), index(0)}, {0.5, 0.5}};
    return episodes;
  };
  EXPECT_EQ(testing::RefusalOf(
                [&] { (void)VerifyMdpSampler(cut_short, r.mdp, r.policy, kHorizon, Options()); }),
            "the sampler's episode 0 of the batch at stream 0 has 2 costs, fewer than N + 1 = 7, "
            "but ends at state 4, which is not terminal");
}

}  // namespace mdp_sampler_check_test
}  // namespace natgrad::verify
