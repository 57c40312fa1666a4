// `natgrad report`: the convergence report (docs/report.md, docs/cli.md).
#ifndef NATGRAD_APP_CLI_REPORT_COMMAND_H_
#define NATGRAD_APP_CLI_REPORT_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

#include "job.h"

namespace natgrad::app::cli {

// @throws std::invalid_argument for bad arguments (main() exits with code 2).
void RunReport(const std::vector<std::string>& args, const Job& job, std::ostream& out);

extern const char kReportUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_REPORT_COMMAND_H_
