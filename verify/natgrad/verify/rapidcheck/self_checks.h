// natgrad's checks of itself, run on the machine where it is installed (`natgrad-selftest`) and
// by its own suite: RapidCheck properties on the generated problems of every family, each of
// natgrad's estimators against the exact targets by the harness's verdicts and each closed-form
// gradient against Richardson differences of its cost. A library whose estimator drops its
// discount, or whose reference differentiates wrongly, fails the check of that family.
//
// False failures: the statistical checks share α = 1e-4 (each 1e-4 / their count, split over
// its cases); the reference checks are exact to their stated tolerance.
#ifndef NATGRAD_VERIFY_RAPIDCHECK_SELF_CHECKS_H_
#define NATGRAD_VERIFY_RAPIDCHECK_SELF_CHECKS_H_

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "natgrad/verify/rapidcheck/verdict_property.h"

namespace natgrad::verify {

struct SelfCheck {
  std::string family;  // "lq-finite", "lq-discounted", "mdp-finite", "mdp-discounted",
                       // "mdp-terminal"
  std::string claim;   // what the check asserts, one line
  // The property's body: draws its case and asserts, inside RapidCheck. `cases` is its case
  // count (the statistical checks split their rate over it).
  std::function<void(int cases)> property;
};

// The verdict options of the statistical checks with `cases` cases: δ = 25 %, β = 5 %, 5 000
// episodes a case in batches of 10, 1e-4 / 6 split over the cases.
[[nodiscard]] PropertyCheckOptions SelfCheckVerdictOptions(int cases);

// Every check, in the order the self-test prints them.
[[nodiscard]] std::vector<SelfCheck> SelfChecks();

struct SelfCheckResult {
  bool passed = false;
  int cases = 0;                        // run before the verdict (or the failure)
  std::map<std::string, int> verdicts;  // tag → cases ("pass", "inconclusive"), if tagged
  std::string failure;                  // RapidCheck's report of the shrunk failure, if any
};

// RapidCheck's run of one check at `seed` with `cases` cases (shrinking a failure).
// @throws std::invalid_argument if cases < 1.
[[nodiscard]] SelfCheckResult RunSelfCheck(const SelfCheck& check, std::uint64_t seed, int cases);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RAPIDCHECK_SELF_CHECKS_H_
