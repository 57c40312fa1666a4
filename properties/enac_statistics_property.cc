// eNAC is consistent on generated LQ problems: it solves A w = b with A = (1/M)Σ_e φ̂_eφ̂_eᵀ and
// b = (1/M)Σ_e φ̂_e R_e (Table 2, steps 4.1–4.3), and both statistics are episode means whose
// expectations have closed forms, E[ψψᵀ] = Σ_t γ^{2t}F_t and E[ψR] = Σ_t γ^{2t}∂_t J
// (FiniteHorizonLqReference::EpisodicNacFisher/Gradient; E[ψ] = 0, E[R] = J_N). By the law of
// large numbers and the continuity of the solve, w → EpisodicNacLimit. The solved w itself is
// heavy-tailed (its η component), so a property on w's error would need ~10⁵ episodes per case
// (docs/verification.md); the statistics are tested instead, by the harness, with the Monte
// Carlo seed drawn from the property's generator.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/sample_size.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

// 200 cases, two assertions each: 400 assertions share 1e-4 of the suite's budget.
const double kRate = verify::BonferroniRate(1e-4, 400);

// ψ = Σ_t γ^t ∇log π_t and R = Σ_t γ^t c_t of one episode.
std::pair<Eigen::VectorXd, double> ScoreSumAndReturn(const Episode& e,
                                                     const GaussianLinearPolicy& policy,
                                                     double gamma) {
  const EpisodeScores s = ScoreEpisode(e, policy, gamma);
  return {DiscountedScoreSum(s, gamma), s.discounted_costs.sum()};
}

RC_GTEST_PROP(EpisodicNac, ItsStatisticsHaveTheClosedFormMeans, ()) {
  const verify::LqCase p = *GenDiscountableLq(3, 2);
  const int horizon = *rc::gen::inRange(0, 10);
  const reference::FiniteHorizonLqReference ref(p.system, p.policy, horizon);
  const verify::EpisodicLqProblem problem{p.system, p.policy, horizon};
  // 200 batches of 20: ψψᵀ's entries have the tails of ε⁴, and T² at a rate of 2.5e-7 needs
  // batch means near normal (60 batches of 10 rejected a correct case of n = m = 1, p = 1.4e-7).
  const verify::UnbiasedCheckOptions options{.batches = 200,
                                             .episodes_per_batch = 20,
                                             .false_failure_rate = kRate,
                                             .seed = *rc::gen::arbitrary<std::uint64_t>()};
  const double gamma = p.system.gamma();
  RC_ASSERT(
      !verify::CheckEstimateMean(
           [&](const std::vector<Episode>& episodes, const GaussianLinearPolicy& policy, double) {
             Eigen::VectorXd mean = Eigen::VectorXd::Zero(policy.ParameterCount());
             for (const Episode& e : episodes) {
               const auto [psi, R] = ScoreSumAndReturn(e, policy, gamma);
               mean += psi * R / static_cast<double>(episodes.size());
             }
             return mean;
           },
           problem, ref.EpisodicNacGradient(), options)
           .rejected);
  RC_ASSERT(!verify::CheckFisherMean(
                 [&](const Episode& e, const GaussianLinearPolicy& policy) {
                   const Eigen::VectorXd psi = ScoreSumAndReturn(e, policy, gamma).first;
                   return Eigen::MatrixXd(psi * psi.transpose());
                 },
                 problem, ref.EpisodicNacFisher(), options)
                 .rejected);
}

}  // namespace
}  // namespace natgrad::properties
