// `natgrad reference lq`: prints the closed-form references of docs/cli.md for an LQ system
// (default: the paper's cart-pole) and a Gaussian linear policy θ.
#ifndef NATGRAD_APP_CLI_REFERENCE_LQ_COMMAND_H_
#define NATGRAD_APP_CLI_REFERENCE_LQ_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

namespace natgrad::app::cli {

// @throws std::invalid_argument for bad arguments or input (main() exits with code 2).
void RunReferenceLq(const std::vector<std::string>& args, std::ostream& out);

extern const char kReferenceLqUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_REFERENCE_LQ_COMMAND_H_
