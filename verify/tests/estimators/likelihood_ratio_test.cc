// Statistical unbiasedness of episodic REINFORCE and GPOMDP against the closed-form ∇J_N,
// with a negative control. Default seed 61, overridable by NATGRAD_SEED.
#include "natgrad/estimators/likelihood_ratio.h"

#include <cmath>
#include <cstdlib>
#include <iostream>

#include <gtest/gtest.h>

#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/seed.h"

namespace natgrad {
namespace likelihood_ratio_test {

// 4 estimator variants × 5 components = 20 two-sided z-tests sharing a false-failure budget
// of 1e-4: 5e-6 each, |z| ≤ 4.56.
constexpr double kCriticalZ = 4.56;
constexpr int kBatches = 300;
constexpr int kEpisodesPerBatch = 20;
constexpr int kHorizon = 10;
constexpr double kGamma = 0.9;

std::uint64_t Seed() { return verify::SeedFromEnvironment(61); }

struct Problem {
  verify::RandomLqProblem lq;
  Eigen::VectorXd gradient;  // closed-form ∇J_N
};

Problem MakeProblem() {
  // Provenance: a random 4-state, 1-action system (closed loop radius 0.8, γ = 0.9, μ_0 ≠ 0).
  RandomEngine engine = RandomStream(60, 0);
  verify::RandomLqProblem lq =
      verify::DrawRandomLqProblem({.state_dim = 4, .action_dim = 1, .gamma = kGamma}, engine);
  const Eigen::VectorXd gradient =
      reference::FiniteHorizonLqReference(lq.system, lq.policy, kHorizon).Gradient();
  return {std::move(lq), gradient};
}

// Mean and standard error of kBatches independent estimates.
template <typename Estimator>
std::pair<Eigen::VectorXd, Eigen::VectorXd> BatchStatistics(const Problem& p, Estimator estimate) {
  const EpisodeSampler sampler(p.lq.system, p.lq.policy);
  const Eigen::Index d = p.lq.policy.ParameterCount();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(d), sum_sq = Eigen::VectorXd::Zero(d);
  for (int b = 0; b < kBatches; ++b) {
    std::vector<Episode> episodes;
    for (int e = 0; e < kEpisodesPerBatch; ++e) {
      RandomEngine engine = RandomStream(Seed(), b * kEpisodesPerBatch + e);
      episodes.push_back(sampler.Sample(kHorizon, engine));
    }
    const Eigen::VectorXd g = estimate(episodes, p.lq.policy);
    sum += g;
    sum_sq += g.cwiseAbs2();
  }
  const Eigen::VectorXd mean = sum / kBatches;
  const Eigen::VectorXd variance = (sum_sq - kBatches * mean.cwiseAbs2()) / (kBatches - 1);
  return {mean, (variance / kBatches).cwiseSqrt()};
}

void ExpectUnbiased(const char* name, const Problem& p,
                    const std::pair<Eigen::VectorXd, Eigen::VectorXd>& stats) {
  const Eigen::VectorXd z = (stats.first - p.gradient).cwiseQuotient(stats.second);
  EXPECT_LE(z.cwiseAbs().maxCoeff(), kCriticalZ)
      << name << ": seed " << Seed() << ", n = " << kBatches << " batches of " << kEpisodesPerBatch
      << "\nestimate " << stats.first.transpose() << "\nclosed form " << p.gradient.transpose()
      << "\nz " << z.transpose() << "\ndetectable bias " << (kCriticalZ * stats.second).transpose();
}

TEST(LikelihoodRatio, ReinforceAndGpomdpAreUnbiased) {
  const Problem p = MakeProblem();
  for (Baseline baseline : {Baseline::kNone, Baseline::kOptimal}) {
    const auto reinforce = BatchStatistics(p, [&](const auto& episodes, const auto& policy) {
      return EstimateReinforce(episodes, policy, kGamma, baseline).gradient;
    });
    const auto gpomdp = BatchStatistics(p, [&](const auto& episodes, const auto& policy) {
      return EstimateGpomdp(episodes, policy, kGamma, baseline).gradient;
    });
    ExpectUnbiased(baseline == Baseline::kNone ? "REINFORCE" : "REINFORCE+b", p, reinforce);
    ExpectUnbiased(baseline == Baseline::kNone ? "GPOMDP" : "GPOMDP+b", p, gpomdp);
    if (baseline == Baseline::kOptimal) {
      // The per-step baselines of GPOMDP use more of the structure: less variance.
      EXPECT_LT(gpomdp.second.squaredNorm(), reinforce.second.squaredNorm());
    }
  }
}

TEST(LikelihoodRatio, BaselinesReduceVariance) {
  const Problem p = MakeProblem();
  const auto plain = BatchStatistics(p, [&](const auto& episodes, const auto& policy) {
    return EstimateReinforce(episodes, policy, kGamma, Baseline::kNone).gradient;
  });
  const auto baselined = BatchStatistics(p, [&](const auto& episodes, const auto& policy) {
    return EstimateReinforce(episodes, policy, kGamma, Baseline::kOptimal).gradient;
  });
  std::cout << "REINFORCE standard error without / with the optimal baseline: "
            << plain.second.norm() << " / " << baselined.second.norm() << "\n";
  EXPECT_LT(baselined.second.norm(), plain.second.norm());
}

TEST(LikelihoodRatio, NegativeControlRejectsAMissingDiscount) {
  // Inject a known bug: returns summed without γ^t. The z-test must reject it.
  const Problem p = MakeProblem();
  const auto buggy = BatchStatistics(p, [&](const auto& episodes, const auto& policy) {
    return EstimateGpomdp(episodes, policy, 1.0, Baseline::kOptimal).gradient;
  });
  const Eigen::VectorXd z = (buggy.first - p.gradient).cwiseQuotient(buggy.second);
  EXPECT_GT(z.cwiseAbs().maxCoeff(), kCriticalZ) << "z " << z.transpose();
}

TEST(LikelihoodRatio, RefusesEmptyOrRaggedBatches) {
  const Problem p = MakeProblem();
  EXPECT_THROW(EstimateReinforce({}, p.lq.policy, kGamma, Baseline::kNone), std::invalid_argument);
  const EpisodeSampler sampler(p.lq.system, p.lq.policy);
  RandomEngine engine = RandomStream(1, 0);
  const std::vector<Episode> ragged = {sampler.Sample(3, engine), sampler.Sample(4, engine)};
  EXPECT_THROW(EstimateGpomdp(ragged, p.lq.policy, kGamma, Baseline::kNone), std::invalid_argument);
}

}  // namespace likelihood_ratio_test
}  // namespace natgrad
