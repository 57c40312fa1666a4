// `natgrad report`: one run writes the whole convergence report (docs/report.md) into a
// directory: index.html, every figure as SVG and PNG (gnuplot), every plotted series as CSV,
// the gnuplot scripts, and summary.json with the headline numbers. Atomic: everything is
// written into a staging directory that then takes DIR's place in one step
// (report_directory.h), so an interrupted run leaves no half-written report and a re-run
// replaces the old one; DIR is replaced only if it is a report (or empty). Without gnuplot,
// CSV and JSON are still written and index.html says that plots were skipped.
#ifndef NATGRAD_APP_REPORT_REPORT_H_
#define NATGRAD_APP_REPORT_REPORT_H_

#include <ostream>
#include <string>

#include "app/report/report_options.h"

namespace natgrad::app::report {

struct ReportResult {
  std::string directory;
  bool plots;  // gnuplot drew the figures
  int figures, data_files;
  double seconds;
};

// Progress goes to `progress`: a bar redrawn in place when `terminal`, plain lines otherwise.
// @throws std::invalid_argument if the directory exists and is not a report, cannot be
//   written, or a JUnit file is bad;
//   std::runtime_error if gnuplot fails on a figure.
ReportResult WriteReport(const ReportOptions& options, std::ostream& progress, bool terminal);

// The experiments of WriteReport, computed and dropped: the part of an MPI job's other ranks,
// whose options.work_sharing needs every rank to take part (the rank that writes calls
// WriteReport).
// @throws std::invalid_argument, std::runtime_error as the experiments do.
void ComputeReport(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_REPORT_H_
