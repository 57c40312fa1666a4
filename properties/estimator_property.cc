// natgrad's self-checks (natgrad/verify/rapidcheck/self_checks.h, what `natgrad-selftest` runs
// on an installed natgrad) as the suite's properties, at RapidCheck's configured seed and case
// count: REINFORCE and GPOMDP unbiased, eNAC consistent, E[ψψᵀ] = F_N and the closed-form
// gradients against Richardson differences, on the generated problems of every family. The
// statistical checks share 1e-4 of the suite's budget; their negative control below.
#include <iostream>
#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/rapidcheck/reaching_generators.h"
#include "natgrad/verify/rapidcheck/self_checks.h"
#include "support/failure_of.h"

namespace natgrad::verify {
namespace {

class SelfChecksPass : public ::testing::TestWithParam<SelfCheck> {};

TEST_P(SelfChecksPass, AtTheConfiguredSeed) {
  const rc::detail::TestParams& params = rc::detail::configuration().testParams;
  const SelfCheckResult r = RunSelfCheck(GetParam(), params.seed, params.maxSuccess);
  EXPECT_TRUE(r.passed) << GetParam().claim << "\n" << r.failure;
  for (const auto& [tag, count] : r.verdicts) std::cout << "  " << count << " " << tag << "\n";
}

INSTANTIATE_TEST_SUITE_P(Natgrad, SelfChecksPass, ::testing::ValuesIn(SelfChecks()),
                         [](const ::testing::TestParamInfo<SelfCheck>& info) {
                           std::string name = info.param.family + "_" + std::to_string(info.index);
                           for (char& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

// The reaching task (not in the self-test, which needs no dmp component): natgrad's REINFORCE
// is unbiased for ∇J(w), at 5e-6 of the suite's budget, with its own negative control.
PropertyCheckOptions ReachingOptions() {
  PropertyCheckOptions options = SelfCheckVerdictOptions(0);
  options.family_false_failure_rate = 5e-6;
  return options;
}

BatchEstimator ReachingReinforce(double scale) {
  return [scale](const EpisodeBatch& b) {
    return Eigen::VectorXd(scale * EstimateReinforce(b.scored, Baseline::kOptimal).gradient);
  };
}

RC_GTEST_PROP(Reaching, ReinforceIsUnbiased, (const ReachingCase& c)) {
  RequireUnbiased(ReachingReinforce(1.0), c, ReachingOptions());
}

TEST(Reaching, ItsPropertyRejectsAGradientHalfAsLongAgain) {
  EXPECT_NE(properties::FailureOf([](const ReachingCase& c) {
              RequireUnbiased(ReachingReinforce(1.5), c, ReachingOptions());
            }).description.find("verdict: fail"),
            std::string::npos);
}

// The negative control at the checks' budget: REINFORCE's gradient 50 % too long (a bias of
// twice δ) fails on both families.
TEST(SelfChecks, RejectAGradientHalfAsLongAgain) {
  const BatchEstimator longer = [](const EpisodeBatch& b) {
    return Eigen::VectorXd(1.5 * EstimateReinforce(b.scored, Baseline::kOptimal).gradient);
  };
  const PropertyCheckOptions options = SelfCheckVerdictOptions(0);
  EXPECT_NE(properties::FailureOf([&](const LqCase& c) {
              RequireUnbiased(longer, c, options);
            }).description.find("verdict: fail"),
            std::string::npos);
  EXPECT_NE(properties::FailureOf([&](const MdpCase& c) {
              RequireUnbiased(longer, c, options);
            }).description.find("verdict: fail"),
            std::string::npos);
}

}  // namespace
}  // namespace natgrad::verify
