// `natgrad learn cartpole`: the paper's experiment 4.1 with one method (docs/cli.md); in an MPI
// job the policies' runs are shared over the ranks and rank 0 writes the same CSV and JSON.
#ifndef NATGRAD_APP_CLI_LEARN_COMMAND_H_
#define NATGRAD_APP_CLI_LEARN_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

#include "job.h"

namespace natgrad::app::cli {

// @throws std::invalid_argument for bad arguments (main() exits with code 2).
void RunLearnCartPole(const std::vector<std::string>& args, const Job& job, std::ostream& out);

extern const char kLearnUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_LEARN_COMMAND_H_
