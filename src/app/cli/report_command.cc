#include "report_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "app/report/report.h"
#include "arguments.h"

namespace natgrad::app::cli {

const char kReportUsage[] =
    "usage: natgrad report [--out DIR] [--seed S] [--quick] [--tests FILE.xml]\n"
    "                      [--statistical-tests FILE.xml]\n"
    "Reproduces the paper's figures into DIR (default report/): index.html, SVG and PNG plots\n"
    "(gnuplot), CSV data and summary.json. --quick runs small experiments for smoke tests.\n"
    "--tests and --statistical-tests read the verification suite's results from CTest JUnit\n"
    "files (ctest --output-junit FILE), as scripts/main.sh does. Progress goes to stderr.\n"
    "See docs/report.md.\n";

void RunReport(const std::vector<std::string>& args, const Job& job, std::ostream& out) {
  const Arguments arguments(args, {"--out", "--seed", "--tests", "--statistical-tests"},
                            {"--quick"});
  report::ReportOptions options;
  if (const auto dir = arguments.Text("--out")) {
    if (dir->empty()) throw std::invalid_argument("--out: must name a directory, got ''");
    options.out_dir = *dir;
  }
  if (const auto seed = arguments.Seed()) options.seed = *seed;
  options.quick = arguments.Has("--quick");
  if (const auto tests = arguments.Text("--tests")) options.tests_junit = *tests;
  if (const auto tests = arguments.Text("--statistical-tests")) options.statistical_junit = *tests;
  options.work_sharing = job.work_sharing();
  if (!job.writes_output()) {
    report::ComputeReport(options);
    return;
  }
  const report::ReportResult r = [&] {
    try {
      return report::WriteReport(options, std::cerr, isatty(STDERR_FILENO));
    } catch (const std::exception& e) {
      // The directory and the JUnit files are this rank's alone to read and write: the others
      // would wait for it in the experiments forever.
      if (job.size() > 1) {
        std::cerr << "natgrad: " << e.what() << "\n";
        job.AbortOthers(2);
      }
      throw;
    }
  }();
  char line[512];
  std::snprintf(line, sizeof line,
                "report written to %s/index.html: %d figures%s, %d CSV files, "
                "summary.json; %.1f s\n",
                r.directory.c_str(), r.figures,
                r.plots ? "" : " (plots skipped: gnuplot not found)", r.data_files, r.seconds);
  out << line;
}

}  // namespace natgrad::app::cli
