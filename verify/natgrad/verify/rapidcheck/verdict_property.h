// The harness's verdicts inside a RapidCheck property: property-test an estimator of one's own
// on generated problems (generators.h) in a few lines,
//
//   RC_GTEST_PROP(MyReinforce, IsUnbiased, (const natgrad::verify::LqCase& c)) {
//     natgrad::verify::RequireUnbiased(MyReinforce, c);
//   }
//
// Each case runs the verdict (verdict.h) on the case's problem at the case's seed, with the
// property's false-failure rate split evenly over its cases: α_case = α_family / max_success
// (RapidCheck's case count, RC_PARAMS), so a correct estimator fails a whole property with
// probability ≤ α_family. A case fails only on a "fail" verdict; "pass" and "inconclusive"
// (a budget too small for δ on that case) are both consistent with a correct estimator, and
// RapidCheck's summary lists how many cases gave each (RC_TAG), so a property whose cases
// were all inconclusive shows that it had no power. On a failure RapidCheck shrinks the
// problem and reports the smallest one that still fails, printed with its documented file and
// the natgrad call that computes its references (problem_case.h), and then the verdict's
// report on it.
#ifndef NATGRAD_VERIFY_RAPIDCHECK_VERDICT_PROPERTY_H_
#define NATGRAD_VERIFY_RAPIDCHECK_VERDICT_PROPERTY_H_

#include <cstdint>
#include <string>
#include <vector>

#include <rapidcheck.h>

#include "natgrad/verify/problem_case.h"
#include "natgrad/verify/verdict.h"
#include "natgrad/verify/verify_unbiased.h"

namespace natgrad::verify {

struct PropertyCheckOptions {
  double relative_tolerance = 0.25;         // δ, relative to the target's norm
  double false_pass_rate = 0.05;            // β, per case
  double family_false_failure_rate = 1e-3;  // α of the whole property, split over its cases
  std::vector<int> batch_sizes;             // empty: each check's own (verdict.h)
  int pilot_batches = 100;
  long long max_episodes_per_case = 40'000;
  int cases = 0;  // the property's case count; 0: RapidCheck's max_success
  // VerdictOptions::control_variates: the verdicts that know the means of statistics of the
  // same episodes test ĝ − B(h − E h), with the same α and β and a smaller variance.
  bool control_variates = true;
};

// α_family / cases, the running property's case count if cases = 0.
// @throws std::invalid_argument naming family_false_failure_rate unless it lies in (0, 1), or
//   cases if it is < 0.
[[nodiscard]] double CaseFalseFailureRate(double family_false_failure_rate, int cases = 0);

// The verdict options of one case: the options above, α_case and the case's seed.
// @throws std::invalid_argument as CaseFalseFailureRate.
[[nodiscard]] VerdictOptions CaseVerdictOptions(const PropertyCheckOptions& options,
                                                std::uint64_t seed);

// A property's verdicts by kind, and the share that decided: (pass + fail)/all.
struct VerdictCounts {
  long long pass = 0, fail = 0, inconclusive = 0;
  [[nodiscard]] long long total() const { return pass + fail + inconclusive; }
  [[nodiscard]] double DecisiveShare() const;  // 0 with no verdict
  [[nodiscard]] std::string Describe() const;  // "170 pass, 0 fail, 30 inconclusive of 200"
};

// Counts the verdicts RequireNoFail sees on this thread while it lives (an inner tally counts
// for itself alone, until it ends).
class VerdictTally {
 public:
  VerdictTally();
  ~VerdictTally();
  VerdictTally(const VerdictTally&) = delete;
  VerdictTally& operator=(const VerdictTally&) = delete;
  [[nodiscard]] const VerdictCounts& counts() const { return counts_; }
  // The innermost live tally of this thread, or null.
  [[nodiscard]] static VerdictTally* Current();
  void Count(Verdict verdict);

 private:
  VerdictCounts counts_;
  VerdictTally* outer_;
};

// Tags the case with the verdict's name and counts it in the current tally, if any; on "fail",
// fails the case with the report.
void RequireNoFail(const VerdictReport& report);

// VerifyUnbiased, VerifyConsistent (against targets().episodic_nac_limit, eNAC's w: a case
// whose Fisher matrix is singular has no such limit and is discarded, RC_PRE) and VerifyFisher
// on one case (LqCase or MdpCase), through RequireNoFail.
template <class Case>
VerdictReport RequireUnbiased(const BatchEstimator& estimator, const Case& c,
                              const PropertyCheckOptions& options = {});
template <class Case>
VerdictReport RequireConsistentWithEpisodicNac(const BatchEstimator& estimator, const Case& c,
                                               const PropertyCheckOptions& options = {});
template <class Case>
VerdictReport RequireFisher(const MatrixEstimator& estimator, const Case& c,
                            const PropertyCheckOptions& options = {});

// ---- implementation ----

// check(problem, verdict options) on the case's problem, through RequireNoFail.
template <class Case, class Check>
VerdictReport RequireVerdictOn(const Case& c, const PropertyCheckOptions& options, Check check) {
  const Problem problem = c.ToProblem();
  VerdictReport report = check(problem, CaseVerdictOptions(options, c.seed));
  RequireNoFail(report);
  return report;
}

template <class Case>
VerdictReport RequireUnbiased(const BatchEstimator& estimator, const Case& c,
                              const PropertyCheckOptions& options) {
  return RequireVerdictOn(c, options, [&](const Problem& problem, const VerdictOptions& o) {
    return VerifyUnbiased(estimator, problem, o);
  });
}

template <class Case>
VerdictReport RequireConsistentWithEpisodicNac(const BatchEstimator& estimator, const Case& c,
                                               const PropertyCheckOptions& options) {
  return RequireVerdictOn(c, options, [&](const Problem& problem, const VerdictOptions& o) {
    RC_PRE(problem.targets().episodic_nac_limit.size() > 0);
    return VerifyConsistent(estimator, problem, problem.targets().episodic_nac_limit, o);
  });
}

template <class Case>
VerdictReport RequireFisher(const MatrixEstimator& estimator, const Case& c,
                            const PropertyCheckOptions& options) {
  return RequireVerdictOn(c, options, [&](const Problem& problem, const VerdictOptions& o) {
    return VerifyFisher(estimator, problem, o);
  });
}

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RAPIDCHECK_VERDICT_PROPERTY_H_
