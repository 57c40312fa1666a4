// `natgrad check`: a verdict with power on one of natgrad's estimators, on an LQ problem or a
// finite MDP (natgrad/verify/verify_unbiased.h), spread over the ranks of an MPI job when
// started by mpirun (docs/cli.md, docs/distributed.md).
#ifndef NATGRAD_APP_CLI_CHECK_COMMAND_H_
#define NATGRAD_APP_CLI_CHECK_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

#include "job.h"

namespace natgrad::app::cli {

// Returns the exit code of the verdict: 0 pass, 3 fail, 4 inconclusive.
// @throws std::invalid_argument for bad arguments (main() exits with code 2).
int RunCheck(const std::vector<std::string>& args, const Job& job, std::ostream& out);

extern const char kCheckUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_CHECK_COMMAND_H_
