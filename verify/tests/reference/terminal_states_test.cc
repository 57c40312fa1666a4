// Terminal states: an episode ends on reaching one. Checked by independent routes on the ten-state
// MDP with its states 8 and 9 terminal: J and ∇J are those of the same chain read as merely
// absorbing (no marks); F_N is the Monte Carlo E[ψψᵀ] of the episodes as they end, ψ the sum of
// the scores of the steps taken (and not the absorbing chain's, which that sample tells apart);
// ∇J is the Richardson derivative of J, episodic and discounted; the sampler's episodes stop at
// the first terminal state.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/reference/average_cost_mdp_reference.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/richardson_gradient.h"
#include "natgrad/verify/seed.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"
#include "support/ten_state_mdp.h"

namespace natgrad::reference {
namespace terminal_states_test {

constexpr double kRoundOff = 1e-12;          // the same sums, terms of Σ_a π∇log π = 0 dropped
constexpr double kGradientTolerance = 1e-7;  // analytic vs Richardson FD, J = O(1)
constexpr double kCriticalZ = 4.42;          // two-sided 1e-5 per entry: ≤ 1.1e-4 over 11 entries
constexpr int kHorizon = 12;

using testing::RefusalOf;

verify::RandomMdp Terminal(double gamma = 0.9) { return testing::TenStateMdp(gamma, 2); }

// The same chain with no state marked terminal: 8 and 9 absorbing at zero cost, acted in.
FiniteMdp Unmarked(const FiniteMdp& mdp) {
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < mdp.action_count(); ++a) P.push_back(mdp.P(a));
  return FiniteMdp(P, mdp.costs(), mdp.start(), mdp.gamma());
}

TEST(TerminalStates, TheModelRefusesOnesThatAreNotAbsorbingAtZeroCost) {
  const FiniteMdp mdp = Terminal().mdp;
  std::vector<FiniteMdp::Transitions> P;
  for (Eigen::Index a = 0; a < 3; ++a) P.push_back(mdp.P(a));
  const auto with = [&](std::vector<Eigen::Index> terminal, const Eigen::MatrixXd& costs) {
    return RefusalOf([&] { FiniteMdp(P, costs, mdp.start(), 0.9, terminal); });
  };
  EXPECT_EQ(with({10}, mdp.costs()), "terminal state 10 must be a state in [0, 10)");
  EXPECT_EQ(with({9, 9}, mdp.costs()), "terminal state 9 is listed twice");
  EXPECT_EQ(with({0}, mdp.costs()).substr(0, 64),
            "terminal state 0 must be absorbing: transitions[0] row 0 needs P");
  Eigen::MatrixXd costs = mdp.costs();
  costs(9, 2) = 0.5;
  EXPECT_EQ(with({9}, costs), "terminal state 9 must cost nothing: costs[9][2] = 0.5, need 0");
  EXPECT_EQ(FiniteMdp(P, mdp.costs(), mdp.start(), 0.9, {9, 8}).terminal_states(),
            (std::vector<Eigen::Index>{8, 9}));
  EXPECT_EQ(RefusalOf([&] { AverageCostMdpReference(mdp, Terminal().policy); }).substr(0, 74),
            "the average-cost reference needs a continuing MDP: state 8 is terminal (an");
}

TEST(TerminalStates, JAndTheGradientAreThoseOfTheAbsorbingChainTheFisherMatrixIsNot) {
  const verify::RandomMdp r = Terminal();
  const FiniteMdp absorbing = Unmarked(r.mdp);
  const EpisodicMdpReference ended(r.mdp, r.policy, kHorizon), acted(absorbing, r.policy, kHorizon);
  EXPECT_EQ(ended.J(), acted.J());
  EXPECT_MATRICES_NEAR(ended.Gradient(), acted.Gradient(), kRoundOff);
  const FiniteMdpReference infinite_ended(r.mdp, r.policy), infinite_acted(absorbing, r.policy);
  EXPECT_NEAR(infinite_ended.J(), infinite_acted.J(), kRoundOff * infinite_acted.J());
  EXPECT_MATRICES_NEAR(infinite_ended.Gradient(), infinite_acted.Gradient(), kRoundOff);
  // The absorbing chain's F adds the scores' noise at 8 and 9: 2.4 and 2.3 times F in norm
  // here (most episodes end within N).
  EXPECT_GT(testing::RelativeError(acted.Fisher(), ended.Fisher()), 1.0);
  EXPECT_GT(testing::RelativeError(infinite_acted.Fisher(), infinite_ended.Fisher()), 1.0);
  for (Eigen::Index s = 0; s < 10; ++s) {
    EXPECT_EQ(ended.Advantages(0).row(s).isZero(), s >= 8) << "state " << s;
  }
}

TEST(TerminalStates, TheGradientIsTheDerivativeOfJ) {
  const verify::RandomMdp r = Terminal(0.95);
  const auto derivative = [&](const auto& J) {
    return verify::RichardsonDifferentiate(
               [&](const Eigen::VectorXd& theta) { return J(r.policy.WithTheta(theta)); },
               r.policy.theta())
        .gradient;
  };
  EXPECT_MATRICES_NEAR(EpisodicMdpReference(r.mdp, r.policy, kHorizon).Gradient(),
                       derivative([&](const GibbsPolicy& p) {
                         return EpisodicMdpReference(r.mdp, p, kHorizon).J();
                       }),
                       kGradientTolerance);
  EXPECT_MATRICES_NEAR(
      FiniteMdpReference(r.mdp, r.policy).Gradient(),
      derivative([&](const GibbsPolicy& p) { return FiniteMdpReference(r.mdp, p).J(); }),
      kGradientTolerance);
}

TEST(TerminalStates, MonteCarloOfTheEpisodesAsTheyEndGivesJAndTheFisherMatrix) {
  // 2·10⁴ episodes; z-tests of J and F_N's 10 distinct entries at 1e-5 each. Power: the
  // absorbing chain's F_N (an action at 8 and 9 too) lies beyond the bound in some entry (by
  // z = 339 at the default seed).
  const verify::RandomMdp r = Terminal();
  const EpisodicMdpReference ref(r.mdp, r.policy, kHorizon);
  const EpisodicMdpReference acted(Unmarked(r.mdp), r.policy, kHorizon);
  const std::uint64_t seed = verify::SeedFromEnvironment(311);
  const MdpSampler sampler(r.mdp, r.policy);
  const int episodes = 20000;
  Eigen::ArrayXd returns(episodes);
  Eigen::MatrixXd outer(16, episodes);  // vec ψψᵀ per episode
  for (int e = 0; e < episodes; ++e) {
    RandomEngine engine = RandomStream(seed, static_cast<std::uint64_t>(e));
    const EpisodeScores scored = sampler.SampleEpisode(kHorizon, r.mdp.gamma(), engine);
    const Eigen::VectorXd psi = scored.scores.rowwise().sum();
    returns(e) = scored.discounted_costs.sum();
    outer.col(e) = (psi * psi.transpose()).reshaped();
  }
  const auto z = [&](const Eigen::ArrayXd& x, double exact) {
    const double mean = x.mean();
    return (mean - exact) / std::sqrt((x - mean).square().sum() / (episodes - 1.0) / episodes);
  };
  EXPECT_LE(std::abs(z(returns, ref.J())), kCriticalZ) << "seed " << seed;
  double largest_acted = 0.0;
  for (Eigen::Index i = 0; i < 4; ++i) {
    for (Eigen::Index j = i; j < 4; ++j) {
      const Eigen::ArrayXd entry = outer.row(i * 4 + j).transpose().array();
      EXPECT_LE(std::abs(z(entry, ref.Fisher()(i, j))), kCriticalZ)
          << "seed " << seed << ", F(" << i << ", " << j << ")";
      largest_acted = std::max(largest_acted, std::abs(z(entry, acted.Fisher()(i, j))));
    }
  }
  EXPECT_GT(largest_acted, kCriticalZ);
}

TEST(TerminalStates, EpisodesStopAtTheFirstTerminalState) {
  const verify::RandomMdp r = Terminal();
  const MdpSampler sampler(r.mdp, r.policy);
  int ended_early = 0, never_started = 0;
  for (std::uint64_t e = 0; e < 400; ++e) {
    RandomEngine engine = RandomStream(5, e);
    Episode path;
    const EpisodeScores scored = sampler.SampleEpisode(kHorizon, 0.9, engine, &path);
    const auto T = static_cast<Eigen::Index>(path.costs.size());
    ASSERT_EQ(scored.scores.cols(), T);
    ASSERT_EQ(scored.discounted_costs.size(), T);
    ASSERT_EQ(path.actions.size(), path.costs.size());
    ASSERT_EQ(path.states.size(), path.costs.size() + 1);
    for (Eigen::Index t = 0; t < T; ++t) {
      ASSERT_FALSE(r.mdp.terminal(static_cast<Eigen::Index>(path.states[t](0)))) << "step " << t;
    }
    const bool last_terminal = r.mdp.terminal(static_cast<Eigen::Index>(path.states.back()(0)));
    ASSERT_TRUE(T == kHorizon + 1 || last_terminal) << "episode " << e << " ended at " << T;
    ended_early += T < kHorizon + 1;
    never_started += T == 0;
  }
  // Start mass 0.073 on states 8 and 9 (31 of these 400 never start), and they are reached
  // (394 end before N + 1).
  EXPECT_GT(never_started, 10);
  EXPECT_GT(ended_early, 300);
}

}  // namespace terminal_states_test
}  // namespace natgrad::reference
