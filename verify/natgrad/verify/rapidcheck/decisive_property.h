// A verdict property that must also have had power: RapidCheck runs it (its configured seed and
// case count, RC_PARAMS) and GoogleTest fails the test if the property fails, or if fewer than
// `min_decisive` of its cases ended "pass" or "fail". A property whose cases are mostly
// inconclusive passes whatever the estimator does at δ (an all-zero estimate, one that ignores
// a parameter): the plain recipe (RC_GTEST_PROP with RequireUnbiased) only lists the share in
// RapidCheck's summary, this one rejects it.
//
//   TEST(MyGpomdp, IsUnbiasedAndDecisiveOnLqSystems) {
//     natgrad::verify::CheckDecisiveProperty([](const natgrad::verify::LqCase& c) {
//       natgrad::verify::RequireUnbiased(MyGpomdp, c);
//     });
//   }
//
// Measured on natgrad's GPOMDP with RequireUnbiased's defaults (docs/verification.md).
#ifndef NATGRAD_VERIFY_RAPIDCHECK_DECISIVE_PROPERTY_H_
#define NATGRAD_VERIFY_RAPIDCHECK_DECISIVE_PROPERTY_H_

#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include "natgrad/verify/rapidcheck/verdict_property.h"

namespace natgrad::verify {

inline constexpr double kDefaultDecisiveShare = 0.8;

// Runs `property` (a callable RapidCheck takes, its arguments generated) on `cases` cases
// (0: RapidCheck's max_success) and returns its verdicts' counts; a failure, RapidCheck giving
// up (too many discarded cases), or a decisive share below min_decisive is a GoogleTest failure
// naming the counts.
template <class Property>
VerdictCounts CheckDecisiveProperty(Property property, double min_decisive = kDefaultDecisiveShare,
                                    int cases = 0) {
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  if (cases > 0) params.maxSuccess = cases;
  VerdictTally tally;
  const rc::detail::TestResult result =
      rc::detail::checkTestable(property, rc::detail::TestMetadata{}, params);
  rc::detail::FailureResult failure;
  rc::detail::GaveUpResult gave_up;
  if (result.match(failure)) {
    std::string shown;
    for (const auto& [type, value] : failure.counterExample) shown += value + "\n";
    ADD_FAILURE() << "the property failed after " << failure.numSuccess << " cases:\n"
                  << shown << failure.description;
  } else if (result.match(gave_up)) {
    ADD_FAILURE() << "RapidCheck gave up after " << gave_up.numSuccess
                  << " cases: " << gave_up.description;
  } else if (tally.counts().DecisiveShare() < min_decisive) {
    ADD_FAILURE() << "the property had no power at its tolerance: "
                  << 100.0 * tally.counts().DecisiveShare() << " % of its cases decided, "
                  << 100.0 * min_decisive << " % needed (" << tally.counts().Describe()
                  << "); raise the per-case budget or the tolerance";
  }
  return tally.counts();
}

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RAPIDCHECK_DECISIVE_PROPERTY_H_
