// REINFORCE and GPOMDP are unbiased for the closed-form ∇J_N on random LQ problems, tested by
// the harness with the Monte Carlo seed drawn from the property's generator (so RapidCheck's
// `reproduce=` replays a failure exactly).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/sample_size.h"
#include "support/lq_generators.h"

namespace natgrad::properties {
namespace {

// 200 cases, two assertions each: 400 assertions share 1e-4 of the suite's budget.
const double kRate = verify::BonferroniRate(1e-4, 400);

RC_GTEST_PROP(Estimators, ReinforceAndGpomdpAreUnbiased, ()) {
  verify::RandomLqProblem p = (*GenLqCase(4, 2)).Draw();
  const verify::EpisodicLqProblem problem{std::move(p.system), std::move(p.policy),
                                          *rc::gen::inRange(0, 10)};
  const verify::UnbiasedCheckOptions options{.batches = 60,
                                             .episodes_per_batch = 10,
                                             .false_failure_rate = kRate,
                                             .seed = *rc::gen::arbitrary<std::uint64_t>()};
  const Baseline baseline = *rc::gen::element(Baseline::kNone, Baseline::kOptimal);
  RC_ASSERT(!verify::CheckUnbiased(
                 [&](const auto& e, const auto& pol, double g) {
                   return EstimateReinforce(e, pol, g, baseline).gradient;
                 },
                 problem, options)
                 .rejected);
  RC_ASSERT(
      !verify::CheckUnbiased([&](const auto& e, const auto& pol,
                                 double g) { return EstimateGpomdp(e, pol, g, baseline).gradient; },
                             problem, options)
           .rejected);
}

}  // namespace
}  // namespace natgrad::properties
