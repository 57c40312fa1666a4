// `natgrad learn arm`: the paper's experiment 4.2 on the MuJoCo arm (docs/cli.md, docs/dmp.md).
#ifndef NATGRAD_APP_CLI_LEARN_ARM_COMMAND_H_
#define NATGRAD_APP_CLI_LEARN_ARM_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

namespace natgrad::app::cli {

// @throws std::invalid_argument for bad arguments (main() exits with code 2).
void RunLearnArm(const std::vector<std::string>& args, std::ostream& out);

extern const char kLearnArmUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_LEARN_ARM_COMMAND_H_
