#include "natgrad/verify/rapidcheck/verdict_property.h"

#include <string>

#include <rapidcheck.h>

#include "natgrad/math/option_checks.h"

namespace natgrad::verify {

double CaseFalseFailureRate(double family_false_failure_rate, int cases) {
  RequireOptionIn("family_false_failure_rate", family_false_failure_rate, 0.0, 1.0, Bounds::kOpen);
  RequireOptionAtLeast("cases", cases, 0);
  if (cases == 0) cases = rc::detail::configuration().testParams.maxSuccess;
  return family_false_failure_rate / (cases > 0 ? cases : 1);
}

VerdictOptions CaseVerdictOptions(const PropertyCheckOptions& options, std::uint64_t seed) {
  VerdictOptions verdict;
  verdict.relative_tolerance = options.relative_tolerance;
  verdict.false_failure_rate =
      CaseFalseFailureRate(options.family_false_failure_rate, options.cases);
  verdict.false_pass_rate = options.false_pass_rate;
  verdict.batch_sizes = options.batch_sizes;
  verdict.pilot_batches = options.pilot_batches;
  verdict.max_episodes = options.max_episodes_per_case;
  verdict.seed = seed;
  verdict.control_variates = options.control_variates;
  return verdict;
}

namespace {
thread_local VerdictTally* current_tally = nullptr;
}  // namespace

double VerdictCounts::DecisiveShare() const {
  return total() == 0 ? 0.0 : static_cast<double>(pass + fail) / static_cast<double>(total());
}

std::string VerdictCounts::Describe() const {
  return std::to_string(pass) + " pass, " + std::to_string(fail) + " fail, " +
         std::to_string(inconclusive) + " inconclusive of " + std::to_string(total());
}

VerdictTally::VerdictTally() : outer_(current_tally) { current_tally = this; }
VerdictTally::~VerdictTally() { current_tally = outer_; }
VerdictTally* VerdictTally::Current() { return current_tally; }

void VerdictTally::Count(Verdict verdict) {
  ++(verdict == Verdict::kPass   ? counts_.pass
     : verdict == Verdict::kFail ? counts_.fail
                                 : counts_.inconclusive);
}

void RequireNoFail(const VerdictReport& report) {
  RC_TAG(std::string(VerdictName(report.verdict)));
  if (VerdictTally* tally = VerdictTally::Current()) tally->Count(report.verdict);
  if (report.verdict == Verdict::kFail) RC_FAIL(report.Describe());
}

}  // namespace natgrad::verify
