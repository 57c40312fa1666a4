// The natgrad command-line program: parses, calls the library, prints (docs/cli.md).
// Exit codes: 0 success, 2 bad arguments or input, 1 an unexpected internal error,
// 128 + N when ended by signal N (SIGINT, SIGTERM, SIGHUP), with nothing written.
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "interrupt_watcher.h"
#include "learn_arm_command.h"
#include "learn_command.h"
#include "reference_lq_command.h"
#include "reference_mdp_command.h"
#include "report_command.h"

namespace {

constexpr char kUsage[] =
    "usage: natgrad <command> [options]\n"
    "commands:\n"
    "  reference lq     closed-form references of an LQ system and a Gaussian policy\n"
    "  reference mdp    exact references of a finite MDP and a Gibbs policy\n"
    "  learn cartpole   the paper's cart-pole experiment with one learning method\n"
    "  learn arm        eNAC or episodic REINFORCE on motor primitives of the humanoid arm\n"
    "  report           the convergence report: the paper's figures as an HTML page\n"
    "Run 'natgrad <command> --help' for the options.\n";

int Run(const std::vector<std::string>& args) {
  if (args.empty()) {  // a usage error: the usage goes to stderr
    std::cerr << kUsage;
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return 0;
  }
  using Command = void (*)(const std::vector<std::string>&, std::ostream&);
  struct Entry {
    const char* group;
    const char* name;
    Command run;
    const char* usage;
  };
  const Entry commands[] = {
      {"reference", "lq", natgrad::cli::RunReferenceLq, natgrad::cli::kReferenceLqUsage},
      {"reference", "mdp", natgrad::cli::RunReferenceMdp, natgrad::cli::kReferenceMdpUsage},
      {"learn", "cartpole", natgrad::cli::RunLearnCartPole, natgrad::cli::kLearnUsage},
      {"learn", "arm", natgrad::cli::RunLearnArm, natgrad::cli::kLearnArmUsage},
      {"report", nullptr, natgrad::cli::RunReport, natgrad::cli::kReportUsage}};
  for (const Entry& c : commands) {
    // A command is one word (name == nullptr) or two.
    const std::size_t words = c.name ? 2 : 1;
    if (args.size() < words || args[0] != c.group || (c.name && args[1] != c.name)) continue;
    const std::vector<std::string> rest(args.begin() + words, args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
      std::cout << c.usage;
      return 0;
    }
    // Buffer the output so that an error leaves nothing half-written on stdout.
    std::ostringstream out;
    c.run(rest, out);
    std::cout << out.str();
    return 0;
  }
  throw std::invalid_argument("unknown command '" + args[0] +
                              (args.size() > 1 ? " " + args[1] : "") + "' (see natgrad --help)");
}

}  // namespace

int main(int argc, char** argv) {
  natgrad::cli::WatchForInterrupts();
  try {
    return Run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::invalid_argument& e) {
    std::cerr << "natgrad: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "natgrad: internal error: " << e.what() << "\n";
    return 1;
  }
}
