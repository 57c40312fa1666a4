// The episodic finite-MDP reference against independent routes (Richardson differences, the
// infinite-horizon reference, Monte Carlo), and the library's estimators on MDP episodes
// against it: REINFORCE and GPOMDP unbiased for ∇J_N, eNAC's statistics and NAC's LSTD-Q(λ)
// statistics unbiased for their closed forms, whose solutions are the exact gradient's.
// 7 assertions share 7e-5 of the suite's budget (1e-5 each); each has a negative control that
// must be rejected. Default seed 5151, NATGRAD_SEED overrides.
#include <cmath>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/estimators/lstdq_critic.h"
#include "natgrad/model/three_state_chain.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/richardson_gradient.h"
#include "natgrad/verify/seed.h"
#include "support/matrix_expect.h"
#include "support/tabular_critic.h"
#include "support/ten_state_mdp.h"

namespace natgrad {
namespace mdp_estimators_test {

constexpr double kRate = 1e-5;
constexpr int kHorizon = 30, kBatches = 200, kEpisodesPerBatch = 20;

std::uint64_t Seed() { return verify::SeedFromEnvironment(5151); }

const Eigen::Vector3d kTheta(0.3, -0.2, 0.5);

std::vector<EpisodeScores> Batch(const MdpSampler& sampler, double gamma, int b) {
  std::vector<EpisodeScores> batch;
  for (int e = 0; e < kEpisodesPerBatch; ++e) {
    RandomEngine engine =
        RandomStream(Seed(), static_cast<std::uint64_t>(b) * kEpisodesPerBatch + e);
    batch.push_back(sampler.SampleEpisode(kHorizon, gamma, engine));
  }
  return batch;
}

TEST(EpisodicMdpReference, GradientMatchesRichardsonDifferences) {
  const FiniteMdp mdp = ThreeStateChain();
  const reference::EpisodicMdpReference ref(mdp, ThreeStateChainPolicy(kTheta), kHorizon);
  const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& theta) {
        return reference::EpisodicMdpReference(mdp, ThreeStateChainPolicy(theta), kHorizon).J();
      },
      kTheta);
  EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, 1e-7);  // smooth, O(1) values
}

TEST(EpisodicMdpReference, LongHorizonsReachTheInfiniteHorizonReference) {
  // γ^600 = 0.95^600 ≈ 4e-14: the truncated sums equal the infinite ones to round-off.
  const FiniteMdp mdp = ThreeStateChain();
  const GibbsPolicy policy = ThreeStateChainPolicy(kTheta);
  const reference::EpisodicMdpReference episodic(mdp, policy, 600);
  const reference::FiniteMdpReference infinite(mdp, policy);
  EXPECT_NEAR(episodic.J(), infinite.J(), 1e-10 * infinite.J());
  EXPECT_MATRICES_NEAR(episodic.Gradient(), infinite.Gradient(), 1e-10);
}

// The three-state chain at kTheta, its sampler and its exact episodic reference.
struct MdpEstimators : ::testing::Test {
  const FiniteMdp mdp = ThreeStateChain();
  const GibbsPolicy policy = ThreeStateChainPolicy(kTheta);
  const MdpSampler sampler{mdp, policy};
  const reference::EpisodicMdpReference ref{mdp, policy, kHorizon};
};

TEST_F(MdpEstimators, MonteCarloCostIsJ) {
  const auto cost = [&](int b) {
    double total = 0.0;
    for (const EpisodeScores& e : Batch(sampler, mdp.gamma(), b)) total += e.discounted_costs.sum();
    return Eigen::VectorXd::Constant(1, total / kEpisodesPerBatch);
  };
  const verify::MeanTestResult ok =
      verify::CheckMeanOfBatches(cost, Eigen::VectorXd::Constant(1, ref.J()), kBatches, kRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  const reference::EpisodicMdpReference longer(mdp, policy, kHorizon + 5);  // control
  const verify::MeanTestResult control =
      verify::CheckMeanOfBatches(cost, Eigen::VectorXd::Constant(1, longer.J()), kBatches, kRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

TEST_F(MdpEstimators, ReinforceAndGpomdpAreUnbiasedForTheExactGradient) {
  const Eigen::VectorXd gradient = ref.Gradient();
  for (const auto& estimator :
       {std::function<Eigen::VectorXd(const std::vector<EpisodeScores>&)>(
            [](const auto& b) { return EstimateReinforce(b, Baseline::kOptimal).gradient; }),
        std::function<Eigen::VectorXd(const std::vector<EpisodeScores>&)>(
            [](const auto& b) { return EstimateGpomdp(b, Baseline::kOptimal).gradient; })}) {
    const auto batch = [&](int b) { return estimator(Batch(sampler, mdp.gamma(), b)); };
    const verify::MeanTestResult ok = verify::CheckMeanOfBatches(batch, gradient, kBatches, kRate);
    EXPECT_FALSE(ok.rejected) << ok.Describe();
    const verify::MeanTestResult control =
        verify::CheckMeanOfBatches(batch, 1.25 * gradient, kBatches, kRate);
    EXPECT_TRUE(control.rejected) << control.Describe();
  }
}

TEST_F(MdpEstimators, EnacStatisticsHaveTheirClosedFormMeans) {
  // E[ψR] = Σ_t γ^{2t}g_t: with A → E[ψψᵀ] as well, eNAC converges to EpisodicNacLimit.
  const auto statistic = [&](int b) {
    Eigen::VectorXd mean = Eigen::VectorXd::Zero(3);
    for (const EpisodeScores& e : Batch(sampler, mdp.gamma(), b)) {
      mean += DiscountedScoreSum(e, mdp.gamma()) * e.discounted_costs.sum() / kEpisodesPerBatch;
    }
    return mean;
  };
  const verify::MeanTestResult ok =
      verify::CheckMeanOfBatches(statistic, ref.EpisodicNacGradient(), kBatches, kRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  const verify::MeanTestResult control =  // the γ^t weighting of ∇J_N instead of γ^{2t}
      verify::CheckMeanOfBatches(statistic, ref.Gradient(), kBatches, kRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

TEST_F(MdpEstimators, TrajectoryFisherIsTheSummedPointFisher) {
  // G = F in its trajectory form (section 3.1): the score of the episode's log density is
  // ψ = Σ_t γ^t∇log π_t (the dynamics carry no θ), and E[ψψᵀ] = Σ_t γ^{2t}F_t because the
  // cross terms E[ψ_tψ_uᵀ], t ≠ u, vanish. This is also eNAC's other statistic.
  const auto outer_product = [&](double discount) {
    return [&, discount](int b) {
      Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(3, 3);
      for (const EpisodeScores& e : Batch(sampler, mdp.gamma(), b)) {
        const Eigen::VectorXd psi = DiscountedScoreSum(e, discount);
        mean += psi * psi.transpose() / kEpisodesPerBatch;
      }
      return mean;
    };
  };
  const verify::MeanTestResult ok = verify::CheckSymmetricMeanOfBatches(
      outer_product(mdp.gamma()), ref.EpisodicNacFisher(), kBatches, kRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  const verify::MeanTestResult control =  // the score summed without its discount
      verify::CheckSymmetricMeanOfBatches(outer_product(1.0), ref.EpisodicNacFisher(), kBatches,
                                          kRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

// NAC's critic (Table 1) on a continuing stream of the chain that starts in its stationary
// distribution μ, so that every (s_t, a_t) ~ μ(s)π(a|s). With Φ̂ the SA×d matrix of
// φ̂(s, a) = [e_s; ∇log π(a|s)], N = P(s'|s, a)[e_s'; 0] (next features), P_SA the state-action
// chain, D = diag(μ(s)π(a|s)) and the trace z_t = Σ_{k≤t} λ^k φ̂_{t−k} of Table 1, T transitions
// accumulate
//   E[A_T] = Φ̂ᵀD Σ_{k<T} (T − k) λ^k P_SA^k (Φ̂ − γN),  E[b_T] = Φ̂ᵀD Σ_{k<T} (T − k) λ^k P_SA^k c,
// and as T → ∞, A_T/T and b_T/T tend to Φ̂ᵀD(I − λP_SA)⁻¹(Φ̂ − γN) and Φ̂ᵀD(I − λP_SA)⁻¹c,
// whose solution is [V; w] exactly: Q = V + ∇log πᵀw lies in the span of φ̂ (one parameter per
// state and two actions), and then the true Q solves the LSTD equations for any λ and weighting.
struct LstdqMeans {
  Eigen::MatrixXd A, limit_A;
  Eigen::VectorXd b, limit_b;
};

LstdqMeans ClosedFormLstdqMeans(const FiniteMdp& mdp, const GibbsPolicy& policy,
                                const Eigen::VectorXd& mu, double trace_decay, int T) {
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();
  const Eigen::Index SA = S * A, d = S + k;
  Eigen::MatrixXd features = Eigen::MatrixXd::Zero(SA, d), next = Eigen::MatrixXd::Zero(SA, d);
  Eigen::MatrixXd P_SA(SA, SA);
  Eigen::VectorXd weights(SA), costs(SA);
  for (Eigen::Index s = 0; s < S; ++s) {
    for (Eigen::Index a = 0; a < A; ++a) {
      const Eigen::Index i = s * A + a;
      features(i, s) = 1.0;
      features.row(i).tail(k) = policy.Score(s, a).transpose();
      const Eigen::VectorXd successor = Eigen::MatrixXd(mdp.P(a)).row(s).transpose();
      next.row(i).head(S) = successor.transpose();
      for (Eigen::Index s2 = 0; s2 < S; ++s2) {
        P_SA.row(i).segment(s2 * A, A) = successor(s2) * policy.Probabilities(s2).transpose();
      }
      weights(i) = mu(s) * policy.Probabilities(s)(a);
      costs(i) = mdp.costs()(s, a);
    }
  }
  const Eigen::MatrixXd G = features - mdp.gamma() * next;
  Eigen::MatrixXd window = Eigen::MatrixXd::Zero(SA, SA), power = Eigen::MatrixXd::Identity(SA, SA);
  for (int lag = 0; lag < T; ++lag, power = trace_decay * power * P_SA) window += (T - lag) * power;
  const Eigen::MatrixXd weighted = features.transpose() * weights.asDiagonal();
  const Eigen::MatrixXd resolvent =
      (Eigen::MatrixXd::Identity(SA, SA) - trace_decay * P_SA).inverse();
  return {weighted * window * G / T, weighted * resolvent * G, weighted * window * costs / T,
          weighted * resolvent * costs};
}

TEST_F(MdpEstimators, LstdqStatisticsHaveTheirClosedFormMeansWhoseSolutionIsTheExactCritic) {
  constexpr double kLambda = 0.9;
  constexpr int kTransitions = 100;
  const reference::FiniteMdpReference infinite(mdp, policy);
  // μ: the left null vector of I − P_π, normalised.
  Eigen::MatrixXd P_pi = Eigen::MatrixXd::Zero(3, 3);
  for (Eigen::Index s = 0; s < 3; ++s) {
    for (Eigen::Index a = 0; a < 2; ++a) {
      P_pi.row(s) += policy.Probabilities(s)(a) * Eigen::MatrixXd(mdp.P(a)).row(s);
    }
  }
  Eigen::MatrixXd system = Eigen::MatrixXd::Identity(3, 3) - P_pi.transpose();
  system.row(2).setOnes();  // replaces one (redundant) balance equation by Σμ = 1
  const Eigen::VectorXd mu = system.fullPivLu().solve(Eigen::Vector3d(0.0, 0.0, 1.0));
  std::vector<FiniteMdp::Transitions> P = {mdp.P(0), mdp.P(1)};
  const FiniteMdp stationary(P, mdp.costs(), mu, mdp.gamma());
  const MdpSampler stationary_sampler(stationary, policy);

  const LstdqMeans means = ClosedFormLstdqMeans(mdp, policy, mu, kLambda, kTransitions);
  Eigen::VectorXd exact(6);
  exact << infinite.V(), infinite.CompatibleWeights();
  EXPECT_MATRICES_NEAR(means.limit_A.fullPivLu().solve(means.limit_b), exact, 1e-10);

  const auto statistics = [&](int batch) {
    LstdqCritic critic(3, 3, {.gamma = mdp.gamma(), .lambda = kLambda});
    RandomEngine engine = RandomStream(Seed(), static_cast<std::uint64_t>(batch));
    testing::FeedTabularCritic(critic, stationary_sampler, policy, kTransitions, engine);
    Eigen::VectorXd v(42);
    v << critic.A().reshaped() / kTransitions, critic.b() / kTransitions;
    return v;
  };
  const auto target = [](const LstdqMeans& m) {
    Eigen::VectorXd v(42);
    v << m.A.reshaped(), m.b;
    return v;
  };
  const verify::MeanTestResult ok =
      verify::CheckMeanOfDependentBatches(statistics, target(means), kBatches, kRate);
  EXPECT_FALSE(ok.rejected) << ok.Describe();
  // Control: the textbook trace z ← γλz + φ̂ instead of Table 1's z ← λz + φ̂.
  const verify::MeanTestResult control = verify::CheckMeanOfDependentBatches(
      statistics,
      target(ClosedFormLstdqMeans(mdp, policy, mu, mdp.gamma() * kLambda, kTransitions)), kBatches,
      kRate);
  EXPECT_TRUE(control.rejected) << control.Describe();
}

TEST(TerminalStates, EpisodesThatEndEarlyCountAsStayingPutWithoutScoreOrCost) {
  // The ten-state MDP with 8 and 9 terminal: 20 episodes of lengths 0 … N + 1 against the same
  // episodes padded to N + 1 steps by zero scores and costs (the absorbing chain's reading).
  const verify::RandomMdp r = testing::TenStateMdp(0.9, 2);
  const MdpSampler sampler(r.mdp, r.policy);
  std::vector<EpisodeScores> ended, padded;
  for (std::uint64_t e = 0; e < 20; ++e) {
    RandomEngine engine = RandomStream(Seed(), e);
    ended.push_back(sampler.SampleEpisode(kHorizon, 0.9, engine));
    EpisodeScores full{
        Eigen::MatrixXd::Zero(4, kHorizon + 1), Eigen::VectorXd::Zero(kHorizon + 1), {}};
    full.scores.leftCols(ended.back().scores.cols()) = ended.back().scores;
    full.discounted_costs.head(ended.back().discounted_costs.size()) =
        ended.back().discounted_costs;
    padded.push_back(std::move(full));
  }
  ASSERT_LT(ended[0].scores.cols(), kHorizon + 1);
  for (const Baseline b : {Baseline::kNone, Baseline::kOptimal}) {
    // Eigen's sums pair their terms by the sum's length: equal to round-off only.
    EXPECT_MATRICES_NEAR(EstimateReinforce(ended, b).gradient,
                         EstimateReinforce(padded, b).gradient, 1e-13);
    EXPECT_EQ(EstimateGpomdp(ended, b).gradient, EstimateGpomdp(padded, b).gradient);
  }
  for (const EnacBaseline b : {EnacBaseline::kNone, EnacBaseline::kConstant}) {
    EXPECT_MATRICES_NEAR(EstimateEpisodicNac(ended, 0.9, b).w,
                         EstimateEpisodicNac(padded, 0.9, b).w, 1e-13);
  }
}

}  // namespace mdp_estimators_test
}  // namespace natgrad
