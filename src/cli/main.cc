// The natgrad command-line program: parses, calls the library, prints (docs/cli.md).
// Exit codes: 0 success, 2 bad arguments or input, 1 an unexpected internal error.
#include <exception>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "reference_lq_command.h"

namespace {

constexpr char kUsage[] =
    "usage: natgrad <command> [options]\n"
    "commands:\n"
    "  reference lq   closed-form references of an LQ system and a Gaussian policy\n"
    "Run 'natgrad reference lq --help' for the options.\n";

int Run(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args.size() >= 2 && args[0] == "reference" && args[1] == "lq") {
    const std::vector<std::string> rest(args.begin() + 2, args.end());
    if (!rest.empty() && (rest[0] == "--help" || rest[0] == "-h")) {
      std::cout << natgrad::cli::kReferenceLqUsage;
      return 0;
    }
    // Buffer the output so that an error leaves nothing half-written on stdout.
    std::ostringstream out;
    natgrad::cli::RunReferenceLq(rest, out);
    std::cout << out.str();
    return 0;
  }
  throw std::invalid_argument("unknown command '" + args[0] + (args.size() > 1 ? " " + args[1] : "") +
                              "' (see natgrad --help)");
}

}  // namespace

int main(int argc, char** argv) {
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
