// A CTest JUnit file (ctest --output-junit FILE), read strictly: the one <testsuite> at the
// root, its `tests` count equal to its <testcase> elements, at least one of them, each with
// one of CTest's statuses (run, fail, notrun, disabled), the suite's time a finite number of
// seconds >= 0. Anything else (another tool's JUnit, a truncated or edited file) is refused by
// name rather than counted: the report's verification table must not show what no run gave.
#ifndef NATGRAD_APP_REPORT_CTEST_JUNIT_H_
#define NATGRAD_APP_REPORT_CTEST_JUNIT_H_

#include <string>

namespace natgrad::app::report {

struct SuiteResults {
  int tests = 0;    // the <testcase> elements
  int passed = 0;   // status "run" without a <failure>
  int failed = 0;   // status "fail", or "run" with a <failure>
  int not_run = 0;  // status "notrun" or "disabled": neither passed nor failed
  double seconds = 0.0;
};

// @throws std::invalid_argument naming the file and the rule if it cannot be read or is not a
//   CTest JUnit file as above.
SuiteResults ReadCtestJunit(const std::string& path);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_CTEST_JUNIT_H_
