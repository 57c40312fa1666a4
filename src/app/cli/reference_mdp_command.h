// `natgrad reference mdp`: the exact references of a Gibbs policy on a finite MDP file.
#ifndef NATGRAD_APP_CLI_REFERENCE_MDP_COMMAND_H_
#define NATGRAD_APP_CLI_REFERENCE_MDP_COMMAND_H_

#include <ostream>
#include <string>
#include <vector>

#include "job.h"

namespace natgrad::app::cli {

// @throws std::invalid_argument for bad arguments or input (main() exits with code 2).
void RunReferenceMdp(const std::vector<std::string>& args, const Job& job, std::ostream& out);

extern const char kReferenceMdpUsage[];

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_REFERENCE_MDP_COMMAND_H_
