#include "natgrad/verify/rapidcheck/self_checks.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <rapidcheck.h>

#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/richardson_gradient.h"

namespace natgrad::verify {
namespace {

// The statistical checks below share 1e-4.
constexpr int kStatisticalChecks = 8;
constexpr double kStatisticalRate = 1e-4 / kStatisticalChecks;
// The truncating families' horizon: shift ≤ 1e-3‖∇J‖, 0.4 % of δ = 25 %.
constexpr double kTruncation = 1e-3;
// natgrad's bound for a closed-form gradient against Richardson differences.
constexpr double kGradientTolerance = 1e-6;

// Drawn as a bool, which RapidCheck prints.
Baseline PickBaseline() {
  const bool optimal = *rc::gen::arbitrary<bool>();
  return optimal ? Baseline::kOptimal : Baseline::kNone;
}

BatchEstimator Reinforce(Baseline baseline) {
  return
      [baseline](const EpisodeBatch& b) { return EstimateReinforce(b.scored, baseline).gradient; };
}
BatchEstimator Gpomdp(Baseline baseline) {
  return [baseline](const EpisodeBatch& b) { return EstimateGpomdp(b.scored, baseline).gradient; };
}

Eigen::VectorXd EpisodicNacW(const EpisodeBatch& b) {
  return EstimateEpisodicNac(b.scored, b.gamma, EnacBaseline::kConstant).w;
}

// E[ψψᵀ] for ψ = Σ_t ∇log π_t, the trajectory's score: F_N (section 3.1, G = F).
Eigen::MatrixXd TrajectoryScoreOuterProduct(const EpisodeBatch& b) {
  const Eigen::Index d = b.scored.front().scores.rows();
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(d, d);
  for (const EpisodeScores& e : b.scored) {
    const Eigen::VectorXd psi = e.scores.rowwise().sum();
    G += psi * psi.transpose();
  }
  return G / static_cast<double>(b.scored.size());
}

// ∇J of the case's targets against Richardson differences of its exact cost.
template <class Case>
void RequireClosedFormGradient(const Case& c, const Eigen::VectorXd& theta) {
  const Eigen::VectorXd exact = c.ToProblem().targets().gradient;
  const Eigen::VectorXd differences =
      RichardsonDifferentiate([&](const Eigen::VectorXd& t) { return c.Cost(t); }, theta).gradient;
  const double error = (exact - differences).norm() / std::max(differences.norm(), 1e-300);
  RC_ASSERT(error <= kGradientTolerance);
}

const LqCaseOptions kDiscountedLq{.kind = HorizonKind::kDiscounted,
                                  .max_state_dim = 3,
                                  .gammas = {0.5, 0.8},
                                  .truncation = kTruncation};
const MdpCaseOptions kDiscountedMdp{
    .kind = HorizonKind::kDiscounted, .gammas = {0.5, 0.8}, .truncation = kTruncation};
const MdpCaseOptions kTerminalMdp{.max_terminal = 2};

}  // namespace

// Most LQ cases are inconclusive on this budget (the tags say so); a bias of 50 % fails (the
// suite's negative control).
PropertyCheckOptions SelfCheckVerdictOptions(int cases) {
  return {.family_false_failure_rate = kStatisticalRate,
          .batch_sizes = {10},
          .pilot_batches = 50,
          .max_episodes_per_case = 5000,
          .cases = cases};
}

std::vector<SelfCheck> SelfChecks() {
  return {
      {"lq-finite", "closed-form ∇J_N = Richardson differences of J_N (1e-6)",
       [](int) {
         const LqCase c = *GenLqCase();
         RequireClosedFormGradient(c, c.policy.Theta());
       }},
      {"lq-finite", "REINFORCE (± optimal baseline) unbiased for ∇J_N",
       [](int cases) {
         RequireUnbiased(Reinforce(PickBaseline()), *GenLqCase(), SelfCheckVerdictOptions(cases));
       }},
      {"lq-discounted", "closed-form ∇J = Richardson differences of J (1e-6)",
       [](int) {
         const LqCase c = *GenLqCase(kDiscountedLq);
         RequireClosedFormGradient(c, c.policy.Theta());
       }},
      {"lq-discounted", "GPOMDP (± optimal baseline) unbiased for ∇J on truncated episodes",
       [](int cases) {
         RequireUnbiased(Gpomdp(PickBaseline()), *GenLqCase(kDiscountedLq),
                         SelfCheckVerdictOptions(cases));
       }},
      {"mdp-finite", "closed-form ∇J_N = Richardson differences of J_N (1e-6)",
       [](int) {
         const MdpCase c = *GenMdpCase();
         RequireClosedFormGradient(c, c.policy.theta());
       }},
      {"mdp-finite", "REINFORCE (± optimal baseline) unbiased for ∇J_N",
       [](int cases) {
         RequireUnbiased(Reinforce(PickBaseline()), *GenMdpCase(), SelfCheckVerdictOptions(cases));
       }},
      {"mdp-finite", "eNAC's w converges to (Σ_t γ^{2t}F_t)⁻¹Σ_t γ^{2t}∂_t J (Table 2)",
       [](int cases) {
         PropertyCheckOptions options = SelfCheckVerdictOptions(cases);
         options.batch_sizes = {20};  // the regression's O(1/n²) remainder far below δ
         RequireConsistentWithEpisodicNac(&EpisodicNacW, *GenMdpCase(), options);
       }},
      {"mdp-finite", "E[ψψᵀ] of the trajectory score = F_N (G = F, section 3.1)",
       [](int cases) {
         RequireFisher(&TrajectoryScoreOuterProduct, *GenMdpCase(), SelfCheckVerdictOptions(cases));
       }},
      {"mdp-discounted", "closed-form ∇J = Richardson differences of J (1e-6)",
       [](int) {
         const MdpCase c = *GenMdpCase(kDiscountedMdp);
         RequireClosedFormGradient(c, c.policy.theta());
       }},
      {"mdp-discounted", "GPOMDP (± optimal baseline) unbiased for ∇J on truncated episodes",
       [](int cases) {
         RequireUnbiased(Gpomdp(PickBaseline()), *GenMdpCase(kDiscountedMdp),
                         SelfCheckVerdictOptions(cases));
       }},
      {"mdp-terminal", "GPOMDP (± optimal baseline) unbiased for ∇J_N on episodes that end",
       [](int cases) {
         RequireUnbiased(Gpomdp(PickBaseline()), *GenMdpCase(kTerminalMdp),
                         SelfCheckVerdictOptions(cases));
       }},
      {"mdp-terminal", "E[ψψᵀ] of the steps taken = F_N on episodes that end",
       [](int cases) {
         RequireFisher(&TrajectoryScoreOuterProduct, *GenMdpCase(kTerminalMdp),
                       SelfCheckVerdictOptions(cases));
       }},
  };
}

SelfCheckResult RunSelfCheck(const SelfCheck& check, std::uint64_t seed, int cases) {
  if (cases < 1) throw std::invalid_argument("cases: must be >= 1, got " + std::to_string(cases));
  rc::detail::TestParams params;
  params.seed = seed;
  params.maxSuccess = cases;
  const auto& property = check.property;
  const rc::detail::TestResult result = rc::detail::checkTestable(
      [&property, cases] { property(cases); }, rc::detail::TestMetadata{}, params);
  SelfCheckResult r;
  rc::detail::SuccessResult success;
  rc::detail::FailureResult failure;
  if (result.match(success)) {
    r.passed = true;
    r.cases = success.numSuccess;
    for (const auto& [tags, count] : success.distribution) {
      if (tags.empty()) continue;
      std::string tag = tags.front();  // RapidCheck shows a string tag quoted
      if (tag.size() >= 2 && tag.front() == '"' && tag.back() == '"')
        tag = tag.substr(1, tag.size() - 2);
      r.verdicts[tag] += count;
    }
  } else if (result.match(failure)) {
    r.cases = failure.numSuccess;
    std::ostringstream out;
    rc::detail::printResultMessage(failure, out);
    r.failure = out.str();
  } else {
    std::ostringstream out;
    rc::detail::printResultMessage(result, out);
    r.failure = out.str();
  }
  return r;
}

}  // namespace natgrad::verify
