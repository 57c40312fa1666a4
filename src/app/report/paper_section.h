// The table "paper vs measured", filled from the other sections' headline numbers (the paper's
// column is the paper's text), and the verification suite's results read from CTest JUnit
// files (ctest --output-junit FILE): tests run, passed and failed, for the suite and for its
// statistical tests (label `statistical`), which scripts/main.sh runs into a file of their own.
#ifndef NATGRAD_APP_REPORT_PAPER_SECTION_H_
#define NATGRAD_APP_REPORT_PAPER_SECTION_H_

#include <map>
#include <optional>
#include <string>

#include "app/report/ctest_junit.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// `headlines` maps a section id to its headline numbers; a suite is empty when no JUnit file
// was given for it.
ReportSection PaperSection(const std::map<std::string, std::map<std::string, double>>& headlines,
                           const std::optional<SuiteResults>& suite,
                           const std::optional<SuiteResults>& statistical);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_PAPER_SECTION_H_
