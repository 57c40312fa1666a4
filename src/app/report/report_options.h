// What every report section is computed with.
#ifndef NATGRAD_APP_REPORT_REPORT_OPTIONS_H_
#define NATGRAD_APP_REPORT_REPORT_OPTIONS_H_

#include <cstdint>
#include <string>

#include "natgrad/math/work_sharing.h"

namespace natgrad::app::report {

struct ReportOptions {
  std::string out_dir = "report";
  std::uint64_t seed = 1;
  bool quick = false;  // smaller runs for smoke tests (docs/report.md lists the sizes)
  // CTest JUnit files (ctest --output-junit) of the suite's other and statistical tests, or empty.
  std::string tests_junit, statistical_junit;
  // Where the cart-pole experiments run their policies (figure 2 and the noise sweep; see
  // CartPoleExperimentOptions::work_sharing): null, on this process's threads.
  const WorkSharing* work_sharing = nullptr;
};

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_REPORT_OPTIONS_H_
