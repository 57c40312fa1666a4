// eNAC (Table 2) converges to the closed-form finite-horizon natural gradient.
#include "natgrad/estimators/episodic_nac.h"

#include <algorithm>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/math/angles.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace episodic_nac_test {

constexpr int kHorizon = 10;

verify::RandomLqProblem Problem(double gamma) {
  // Provenance: a random 3-state, 1-action system (radius 0.8, μ_0 ≠ 0); γ as given (1 is the
  // paper's episodic case; the generator needs γ < 1, so draw at 0.9 and re-discount).
  RandomEngine engine = RandomStream(70, 0);
  verify::RandomLqProblem p =
      verify::DrawRandomLqProblem({.state_dim = 3, .action_dim = 1, .gamma = 0.9}, engine);
  return {p.system.WithGamma(gamma), p.policy};
}

// Relative error of eNAC's w after each count of episodes, for one seed.
std::vector<double> Errors(const verify::RandomLqProblem& p, const Eigen::VectorXd& target,
                           const std::vector<int>& counts, std::uint64_t seed,
                           EnacBaseline baseline = EnacBaseline::kConstant) {
  const EpisodeSampler sampler(p.system, p.policy);
  EpisodicNacCritic critic(p.policy.ParameterCount(), baseline);
  std::vector<double> errors;
  int added = 0;
  for (int count : counts) {
    for (; added < count; ++added) {
      RandomEngine engine = RandomStream(seed, added);
      critic.Add(sampler.Sample(kHorizon, engine), p.policy, p.system.gamma());
    }
    errors.push_back((critic.Solve().w - target).norm() / target.norm());
  }
  return errors;
}

double MedianOf(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(EpisodicNac, ConvergesToTheFiniteHorizonNaturalGradientForGammaOne) {
  // Over 8 seeds, the median relative error at 16 000 episodes is below 5 % and a quarter
  // (±) of that at 1 000 (1/√16 = 0.25; accepted ratio ≤ 0.45 for 8-seed scatter).
  const verify::RandomLqProblem p = Problem(1.0);
  const Eigen::VectorXd target =
      reference::FiniteHorizonLqReference(p.system, p.policy, kHorizon).NaturalGradient();
  std::vector<double> early, late;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    const std::vector<double> e = Errors(p, target, {1000, 16000}, 700 + seed);
    early.push_back(e[0]);
    late.push_back(e[1]);
  }
  std::cout << "median relative error at 1000 / 16000 episodes: " << MedianOf(early) << " / "
            << MedianOf(late) << "\n";
  EXPECT_LT(MedianOf(late), 0.05);
  EXPECT_LT(MedianOf(late), 0.45 * MedianOf(early));
}

TEST(EpisodicNac, ConvergesToItsDocumentedLimitForGammaBelowOne) {
  // With γ = 0.8, w → (Σγ^{2t}F_t)⁻¹Σγ^{2t}∂_tJ, which differs from F_N⁻¹∇J_N; the estimate at
  // 16 000 episodes must be near the former (5 %) and, as a negative control, far from the
  // latter (the two differ by more than 10 %).
  const verify::RandomLqProblem p = Problem(0.8);
  const reference::FiniteHorizonLqReference ref(p.system, p.policy, kHorizon);
  const Eigen::VectorXd limit = ref.EpisodicNacLimit();
  const Eigen::VectorXd natural = ref.NaturalGradient();
  ASSERT_GT((limit - natural).norm() / natural.norm(), 0.1);
  const double error = Errors(p, limit, {16000}, 800)[0];
  EXPECT_LT(error, 0.05);
  const double error_to_natural = Errors(p, natural, {16000}, 800)[0];
  EXPECT_GT(error_to_natural, 0.08);
}

TEST(EpisodicNac, StartStateBaselineHasTheSameLimit) {
  // Regressing the returns on [ψ; φ(x_0)] instead of [ψ; 1]: E[ψ | x_0] = 0 leaves w's limit
  // unchanged. Over 8 seeds the median error at 16 000 episodes is below 5 %.
  const verify::RandomLqProblem p = Problem(1.0);
  const Eigen::VectorXd target =
      reference::FiniteHorizonLqReference(p.system, p.policy, kHorizon).NaturalGradient();
  std::vector<double> late;
  for (std::uint64_t seed = 0; seed < 8; ++seed) {
    late.push_back(Errors(p, target, {16000}, 900 + seed, EnacBaseline::kStartState)[0]);
  }
  EXPECT_LT(MedianOf(late), 0.05);
}

TEST(EpisodicNac, StartStateBaselineRemovesTheStartStatesSpreadOnTheCartPole) {
  // Deterministic cart-pole transitions, centre policy, γ = 0.99, 1 s episodes: the returns
  // vary mostly with x_0 ~ N(0, 0.1 I), which the constant baseline cannot absorb. Median over
  // 21 batches of 50 episodes of the Fisher-metric angle to EpisodicNacLimit (docs/
  // estimators.md; here 6.6° against 107°; asserted: below 15°, above 45°).
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.0);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  constexpr int kCartPoleHorizon = 59;
  const reference::FiniteHorizonLqReference ref(system, policy, kCartPoleHorizon);
  const EpisodeSampler sampler(system, policy);
  std::vector<double> constant, start_state;
  for (int batch = 0; batch < 21; ++batch) {
    std::vector<Episode> episodes;
    for (int e = 0; e < 50; ++e) {
      RandomEngine engine = RandomStream(74, static_cast<std::uint64_t>(batch) * 50 + e);
      episodes.push_back(sampler.Sample(kCartPoleHorizon, engine));
    }
    for (auto [baseline, angles] : {std::pair{EnacBaseline::kConstant, &constant},
                                    std::pair{EnacBaseline::kStartState, &start_state}}) {
      angles->push_back(MetricAngle(EstimateEpisodicNac(episodes, policy, 0.99, baseline).w,
                                    ref.EpisodicNacLimit(), ref.Fisher()));
    }
  }
  std::cout << "median angle, constant / start-state baseline: " << MedianOf(constant) << " / "
            << MedianOf(start_state) << " rad\n";
  EXPECT_LT(MedianOf(start_state), 15.0 * std::numbers::pi / 180.0);
  EXPECT_GT(MedianOf(constant), 45.0 * std::numbers::pi / 180.0);
}

TEST(EpisodicNac, StartStateBaselineNeedsStartFeatures) {
  const verify::RandomLqProblem p = Problem(1.0);
  const EpisodeSampler sampler(p.system, p.policy);
  RandomEngine engine = RandomStream(73, 0);
  EpisodeScores scored = ScoreEpisode(sampler.Sample(kHorizon, engine), p.policy, 1.0);
  EXPECT_EQ(scored.start_features.size(), 7);  // 6 quadratic monomials of x_0 ∈ R³ and 1
  EpisodicNacCritic critic(p.policy.ParameterCount(), EnacBaseline::kStartState);
  critic.Add(scored, 1.0);
  EXPECT_EQ(critic.Solve().v.size(), 7);
  scored.start_features.resize(4);
  EXPECT_THROW(critic.Add(scored, 1.0), std::invalid_argument);
  scored.start_features.resize(0);
  EXPECT_THROW(
      EpisodicNacCritic(p.policy.ParameterCount(), EnacBaseline::kStartState).Add(scored, 1.0),
      std::invalid_argument);
}

TEST(EpisodicNac, ForgettingKeepsTheSolutionAndValidates) {
  const verify::RandomLqProblem p = Problem(1.0);
  EpisodicNacCritic critic(p.policy.ParameterCount(), EnacBaseline::kConstant);
  EXPECT_THROW(critic.Solve(), std::invalid_argument);
  const EpisodeSampler sampler(p.system, p.policy);
  for (int e = 0; e < 50; ++e) {
    RandomEngine engine = RandomStream(71, e);
    critic.Add(sampler.Sample(kHorizon, engine), p.policy, 1.0);
  }
  const EpisodicNacSolution before = critic.Solve();
  EXPECT_EQ(before.diagnostics.samples, 50);
  EXPECT_GT(before.diagnostics.condition_number, 1.0);
  critic.Forget(0.5);
  EXPECT_MATRICES_NEAR(critic.Solve().w, before.w, 1e-10);
  EXPECT_THROW(critic.Forget(-0.1), std::invalid_argument);
}

TEST(EpisodicNac, SingularSystemIsRegularisedAndReported) {
  // One episode cannot determine 5 parameters and a baseline: the solve is regularised, the
  // diagnostics say so, and w is finite.
  const verify::RandomLqProblem p = Problem(1.0);
  const EpisodeSampler sampler(p.system, p.policy);
  RandomEngine engine = RandomStream(72, 0);
  const EpisodicNacSolution s = EstimateEpisodicNac({sampler.Sample(kHorizon, engine)}, p.policy,
                                                    1.0, EnacBaseline::kConstant);
  EXPECT_GT(s.diagnostics.regularisation, 0.0);
  EXPECT_GT(s.diagnostics.condition_number, kMaxCondition);
  EXPECT_TRUE(s.w.allFinite());
}

}  // namespace episodic_nac_test
}  // namespace natgrad
