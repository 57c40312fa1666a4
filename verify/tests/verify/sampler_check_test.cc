// The sampler check on a simulator written by hand (not natgrad's EpisodeSampler): the model's
// own episodes pass, in either form of the policy and from a fixed start; a transition noise
// 20 % too large, costs reported one step late and a start shifted by 20 % of its root mean
// square fail. The same simulator as a Problem's own sampler: an estimator's verdicts on it. The
// exact step moments agree with the finite-horizon reference. Verdicts at δ = 10 %, α = 1e-4 each
// (as the other verdict tests).
#include "natgrad/verify/sampler_check.h"

#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/estimators/score_sums.h"
#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/lq_step_moments.h"
#include "natgrad/verify/problem.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::verify {
namespace sampler_check_test {

constexpr double kRoundOff = 1e-12;  // two sums of the same O(N·n³) recursion
constexpr int kHorizon = 6;

// Provenance: a coupled 2-state, 2-action system whose closed loop contracts by ≈ 0.6 a step
// (so a cost one step late differs by far more than δ), γ = 0.95, μ_0 = (1, −0.5).
LinearQuadraticSystem TwoActionSystem(const Eigen::Matrix2d& Sigma0 = 0.01 *
                                                                      Eigen::Matrix2d::Identity()) {
  Eigen::Matrix2d A, B;
  A << 0.9, 0.2, -0.1, 0.8;
  B << 0.5, 0.0, 0.1, 0.4;
  return LinearQuadraticSystem(
      A, B, Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.3, 0.2).asDiagonal().toDenseMatrix(),
      Sigma0, 0.02 * Eigen::Matrix2d::Identity(), Eigen::Vector2d(1.0, -0.5), 0.95);
}

GaussianLinearPolicy TwoActionPolicy() {
  Eigen::Matrix2d K;
  K << -0.6, -0.2, 0.1, -0.5;
  return GaussianLinearPolicy(K, Eigen::Vector2d(1.0, 0.5), 0.1);
}

// A user's simulator of the model, with the three bugs as switches.
struct HandSimulator {
  LinearQuadraticSystem system;
  GaussianLinearPolicy policy;
  double noise_scale = 1.0;  // bug: the transition noise's standard deviation scaled
  bool late_cost = false;    // bug: c_t reported as the cost of step t + 1
  Eigen::Vector2d start_shift = Eigen::Vector2d::Zero();  // bug: μ_0 moved

  std::vector<Episode> operator()(RandomSeed first, int count) const {
    const Eigen::MatrixXd start_factor = system.Sigma0().llt().matrixL();
    const Eigen::MatrixXd noise_factor = system.SigmaT().llt().matrixL();
    std::vector<Episode> episodes;
    for (int e = 0; e < count; ++e) {
      RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
      Eigen::VectorXd x =
          system.mu0() + start_shift + start_factor * StandardNormalVector(2, engine);
      Episode episode;
      std::vector<double> costs;
      for (int t = 0; t <= kHorizon + 1; ++t) {
        const Eigen::VectorXd u =
            policy.K() * x + policy.Sigma().cwiseProduct(StandardNormalVector(2, engine));
        costs.push_back(x.dot(system.Q() * x) + u.dot(system.R() * u));
        episode.states.push_back(x);
        episode.actions.push_back(u);
        x = system.A() * x + system.B() * u +
            noise_scale * noise_factor * StandardNormalVector(2, engine);
      }
      episode.actions.pop_back();  // u_0 … u_N beside x_0 … x_{N+1}
      episode.costs.assign(costs.begin() + (late_cost ? 1 : 0),
                           costs.begin() + (late_cost ? 1 : 0) + kHorizon + 1);
      episodes.push_back(std::move(episode));
    }
    return episodes;
  }
};

VerdictOptions Options() {
  VerdictOptions o;
  o.relative_tolerance = 0.1;
  o.seed = SeedFromEnvironment(14);
  return o;
}

VerdictReport Check(const HandSimulator& simulator) {
  return VerifyLqSampler(simulator, simulator.system, simulator.policy, kHorizon, Options());
}

TEST(LqStepMoments, SumToTheFiniteHorizonReference) {
  const LinearQuadraticSystem system = TwoActionSystem();
  const std::vector<reference::StepMoments> steps =
      reference::LqStepMoments(system, TwoActionPolicy(), kHorizon);
  const reference::FiniteHorizonLqReference ref(system, TwoActionPolicy(), kHorizon);
  double J = 0.0, discount = 1.0;
  Eigen::Matrix2d summed = Eigen::Matrix2d::Zero();
  for (const reference::StepMoments& m : steps) {
    J += discount * m.expected_cost;
    discount *= system.gamma();
    summed += m.second_moment;
    // E[xxᵀ] − E[x]E[x]ᵀ is a covariance: positive semi-definite.
    const Eigen::Matrix2d covariance = m.second_moment - m.mean * m.mean.transpose();
    EXPECT_GE(covariance.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
  }
  EXPECT_NEAR(J, ref.J(), kRoundOff * ref.J());
  EXPECT_MATRICES_NEAR(summed, ref.SummedStateMoment(), kRoundOff * summed.norm());
}

TEST(SamplerCheck, TheModelsOwnEpisodesPass) {
  const VerdictReport report = Check({TwoActionSystem(), TwoActionPolicy()});
  EXPECT_EQ(report.verdict, Verdict::kPass) << report.Describe();
  EXPECT_EQ(report.labels.front(), "E[x_0[0]]");
  EXPECT_EQ(report.labels.back(), "E[c_6]");
  EXPECT_EQ(report.labels.size(), 7u * 6u);  // 2 means, 3 second moments, 1 cost a step
  // The same π in another parameterisation is the same model.
  const VerdictReport general =
      VerifyLqSampler(HandSimulator{TwoActionSystem(), TwoActionPolicy()}, TwoActionSystem(),
                      Parameterised(TwoActionPolicy()), kHorizon, Options());
  EXPECT_EQ(general.verdict, Verdict::kPass) << general.Describe();
}

TEST(SamplerCheck, AFixedStartIsCheckedThroughTheStepsItDrives) {
  // Σ_0 = 0: x_0 is the constant μ_0, whose moments leave the test (a constant entry gives a
  // test nothing to see); E[c_0] and every later step stay.
  const HandSimulator simulator{TwoActionSystem(Eigen::Matrix2d::Zero()), TwoActionPolicy()};
  const VerdictReport report = Check(simulator);
  EXPECT_EQ(report.verdict, Verdict::kPass) << report.Describe();
  EXPECT_EQ(report.labels.front(), "E[c_0]");
  HandSimulator shifted = simulator;
  shifted.start_shift = Eigen::Vector2d(0.2, 0.0);
  const VerdictReport wrong = Check(shifted);
  EXPECT_EQ(wrong.verdict, Verdict::kFail) << wrong.Describe();
}

TEST(SamplerCheck, RealisticSimulatorBugsFail) {
  HandSimulator noisy{TwoActionSystem(), TwoActionPolicy()};
  noisy.noise_scale = 1.2;
  HandSimulator late{TwoActionSystem(), TwoActionPolicy()};
  late.late_cost = true;
  HandSimulator shifted{TwoActionSystem(), TwoActionPolicy()};
  shifted.start_shift = Eigen::Vector2d(0.2, 0.0);
  for (const HandSimulator& bug : {noisy, late, shifted}) {
    const VerdictReport report = Check(bug);
    EXPECT_EQ(report.verdict, Verdict::kFail) << report.Describe();
  }
}

TEST(OwnSampler, EstimatorVerdictsOnTheUsersEpisodesAgainstTheModelsTargets) {
  // natgrad's GPOMDP on the hand simulator's episodes (scored with the policy): the model's
  // own pass; with costs one step late the same estimator fails, as it estimates another
  // problem's gradient. No control variates on a user's batches, even when asked for.
  const auto own = [](const HandSimulator& simulator) {
    return Problem::FiniteHorizonLq(simulator.system, simulator.policy, kHorizon)
        .WithSampler([simulator](RandomSeed first, int count) {
          EpisodeBatch batch;
          batch.episodes = simulator(first, count);
          for (const Episode& e : batch.episodes) {
            batch.scored.push_back(ScoreEpisode(e, simulator.policy, simulator.system.gamma()));
          }
          batch.gamma = simulator.system.gamma();
          return batch;
        });
  };
  const auto gpomdp = [](const EpisodeBatch& batch) {
    return EstimateGpomdp(batch.scored, Baseline::kOptimal).gradient;
  };
  VerdictOptions o = Options();
  o.relative_tolerance = 0.25;
  o.control_variates = true;
  const Problem good = own({TwoActionSystem(), TwoActionPolicy()});
  EXPECT_FALSE(good.natgrads_sampler());
  const VerdictReport pass = VerifyUnbiased(gpomdp, good, o);
  EXPECT_EQ(pass.verdict, Verdict::kPass) << pass.Describe();
  EXPECT_TRUE(pass.control_variates.empty());
  HandSimulator late{TwoActionSystem(), TwoActionPolicy()};
  late.late_cost = true;
  const VerdictReport fail = VerifyUnbiased(gpomdp, own(late), o);
  EXPECT_EQ(fail.verdict, Verdict::kFail) << fail.Describe();
}

TEST(SamplerCheck, DefaultStepsAreAllOrADoublingSequenceEndingAtTheHorizon) {
  EXPECT_EQ(DefaultCheckedSteps(5, 2), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  // The cart-pole: 4 + 10 + 1 = 15 moments a step, 8 steps fit in 128.
  EXPECT_EQ(DefaultCheckedSteps(300, 4), (std::vector<int>{0, 1, 2, 4, 8, 16, 32, 300}));
  EXPECT_EQ(DefaultCheckedSteps(0, 60), (std::vector<int>{0}));
  EXPECT_EQ(DefaultCheckedSteps(9, 60), (std::vector<int>{0, 9}));
}

TEST(SamplerCheck, RefusesStepsAndEpisodesThatDoNotFitNamingTheRule) {
  const HandSimulator simulator{TwoActionSystem(), TwoActionPolicy()};
  const auto check = [&](const EpisodeDraw& draw, std::vector<int> steps) {
    return testing::RefusalOf([&] {
      (void)VerifyLqSampler(draw, simulator.system, simulator.policy, kHorizon, Options(),
                            std::move(steps));
    });
  };
  EXPECT_EQ(check(simulator, {0, 7}), "checked step 7 must lie in [0, 6]");
  EXPECT_EQ(check(simulator, {2, 2}), "checked step 2 is given twice");
  const EpisodeDraw short_episodes = [&](RandomSeed first, int count) {
    std::vector<Episode> episodes = simulator(first, count);
    episodes.front().costs.pop_back();
    return episodes;
  };
  EXPECT_NE(check(short_episodes, {}).find("must have N + 1 = 7 costs"), std::string::npos);
}

}  // namespace sampler_check_test
}  // namespace natgrad::verify
