// `natgrad learn cartpole`: the paper's experiment 4.1 with one method (docs/cli.md).
#ifndef NATGRAD_CLI_LEARN_COMMAND_H_
#define NATGRAD_CLI_LEARN_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

namespace natgrad::cli {

// @throws std::invalid_argument for bad arguments (main() exits with code 2).
void RunLearnCartPole(const std::vector<std::string>& args, std::ostream& out);

extern const char kLearnUsage[];

}  // namespace natgrad::cli

#endif  // NATGRAD_CLI_LEARN_COMMAND_H_
