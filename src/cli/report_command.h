// `natgrad report`: the convergence report (docs/report.md, docs/cli.md).
#ifndef NATGRAD_CLI_REPORT_COMMAND_H_
#define NATGRAD_CLI_REPORT_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

#include "job.h"

namespace natgrad::cli {

// @throws std::invalid_argument for bad arguments (main() exits with code 2).
void RunReport(const std::vector<std::string>& args, const Job& job, std::ostream& out);

extern const char kReportUsage[];

}  // namespace natgrad::cli

#endif  // NATGRAD_CLI_REPORT_COMMAND_H_
