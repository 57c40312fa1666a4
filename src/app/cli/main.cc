// The natgrad command-line program: parses, calls the library, prints (docs/cli.md).
// Exit codes: 0 success, 2 bad arguments or input or an output that cannot be written (a full
// disk, /dev/full), 1 an unexpected internal error, 3 and 4 a check's fail and inconclusive
// verdicts,
// 128 + N when ended by signal N (SIGINT, SIGTERM, SIGHUP), with nothing written.
// Started by an MPI launcher (mpirun -n K natgrad check …), every rank runs the command and
// rank 0 alone prints (job.h); only `check`, `learn cartpole`, `report` and `reference mdp
// --solver petsc` may run on more than one rank.
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "check_command.h"
#include "interrupt_watcher.h"
#include "job.h"
#include "learn_arm_command.h"
#include "learn_command.h"
#include "natgrad/io/standard_output.h"
#include "reference_lq_command.h"
#include "reference_mdp_command.h"
#include "report_command.h"

namespace {

// A command whose only outcome short of an error is success.
template <void (*command)(const std::vector<std::string>&, std::ostream&)>
int Succeeds(const std::vector<std::string>& args, std::ostream& out) {
  command(args, out);
  return 0;
}

constexpr char kUsage[] =
    "usage: natgrad <command> [options]\n"
    "commands:\n"
    "  reference lq     closed-form references of an LQ system and a Gaussian policy\n"
    "  reference mdp    exact references of a finite MDP and a Gibbs policy\n"
    "  check            a verdict on one of natgrad's estimators (on MPI ranks under mpirun)\n"
    "  learn cartpole   the paper's cart-pole experiment with one learning method\n"
    "  learn arm        eNAC or episodic REINFORCE on motor primitives of the humanoid arm\n"
    "  report           the convergence report: the paper's figures as an HTML page\n"
    "  help [command]   this text, or a command's options\n"
    "Run 'natgrad help <command>' (or 'natgrad <command> --help') for its options,\n"
    "'natgrad --version' for the version.\n";

bool AsksForHelp(const std::string& word) { return word == "--help" || word == "-h"; }

// The usage of a group of two-word commands ("reference", "learn"): kUsage's lines of the
// group; empty if `group` is none.
std::string GroupUsage(const std::string& group) {
  std::istringstream lines(kUsage);
  std::string usage;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  " + group + " ", 0) == 0 && line.size() > group.size() + 3 &&
        line[group.size() + 3] != ' ') {
      usage += line + "\n";
    }
  }
  if (usage.empty()) return usage;
  return "usage: natgrad " + group + " <command> [options]\ncommands:\n" + usage + "Run 'natgrad " +
         group + " <command> --help' for the options.\n";
}

// libgomp starts as many threads as OMP_NUM_THREADS asks, and crashes when it cannot (100 000
// segfaults in thread creation): natgrad refuses counts past 1 024 a level, beyond the hardware
// threads of any machine it runs on, where its parallel loops gain nothing.
void RequireThreadCounts() {
  const char* value = std::getenv("OMP_NUM_THREADS");
  if (value == nullptr) return;
  std::stringstream levels(value);
  for (std::string level; std::getline(levels, level, ',');) {
    std::erase(level, ' ');
    const bool count = !level.empty() && level.size() <= 4 &&
                       level.find_first_not_of("0123456789") == std::string::npos &&
                       std::stoi(level) <= 1024;
    if (!count) {
      throw std::invalid_argument(std::string("OMP_NUM_THREADS=") + value +
                                  ": each level must be a thread count of at most 1024");
    }
  }
}

int Run(const std::vector<std::string>& args, const natgrad::app::cli::Job& job) {
  RequireThreadCounts();
  if (args.empty()) {  // a usage error: the usage goes to stderr
    std::cerr << kUsage;
    return 2;
  }
  if (AsksForHelp(args[0]) || (args[0] == "help" && args.size() == 1)) {
    if (job.writes_output()) natgrad::WriteStandardOutput(kUsage);
    return 0;
  }
  if (args[0] == "--version") {
    if (job.writes_output()) natgrad::WriteStandardOutput("natgrad " NATGRAD_VERSION "\n");
    return 0;
  }
  // `natgrad help <command>` is `natgrad <command> --help`.
  const bool help = args[0] == "help";
  std::vector<std::string> words(args.begin() + (help ? 1 : 0), args.end());
  if (help) words.emplace_back("--help");
  // A group's name alone, or with --help: its commands.
  if (const std::string usage = GroupUsage(words[0]);
      !usage.empty() && (words.size() == 1 || AsksForHelp(words[1]))) {
    if (words.size() == 1) {  // a usage error: the usage goes to stderr
      std::cerr << usage;
      return 2;
    }
    if (job.writes_output()) natgrad::WriteStandardOutput(usage);
    return 0;
  }
  using Command = std::function<int(const std::vector<std::string>&, std::ostream&)>;
  struct Entry {
    const char* group;
    const char* name;
    Command run;
    const char* usage;
    bool distributed = false;  // may run on the ranks of an MPI job
  };
  const Entry commands[] = {
      {"reference", "lq", Succeeds<natgrad::app::cli::RunReferenceLq>,
       natgrad::app::cli::kReferenceLqUsage},
      {"reference", "mdp",
       [&job](const std::vector<std::string>& rest, std::ostream& out) {
         natgrad::app::cli::RunReferenceMdp(rest, job, out);
         return 0;
       },
       natgrad::app::cli::kReferenceMdpUsage, true},
      {"check", nullptr,
       [&job](const std::vector<std::string>& rest, std::ostream& out) {
         return natgrad::app::cli::RunCheck(rest, job, out);
       },
       natgrad::app::cli::kCheckUsage, true},
      {"learn", "cartpole",
       [&job](const std::vector<std::string>& rest, std::ostream& out) {
         natgrad::app::cli::RunLearnCartPole(rest, job, out);
         return 0;
       },
       natgrad::app::cli::kLearnUsage, true},
      {"learn", "arm", Succeeds<natgrad::app::cli::RunLearnArm>, natgrad::app::cli::kLearnArmUsage},
      {"report", nullptr,
       [&job](const std::vector<std::string>& rest, std::ostream& out) {
         natgrad::app::cli::RunReport(rest, job, out);
         return 0;
       },
       natgrad::app::cli::kReportUsage, true}};
  for (const Entry& c : commands) {
    // A command is one word (name == nullptr) or two.
    const std::size_t length = c.name ? 2 : 1;
    if (words.size() < length || words[0] != c.group || (c.name && words[1] != c.name)) continue;
    const std::vector<std::string> rest(words.begin() + length, words.end());
    if (!rest.empty() && AsksForHelp(rest[0])) {
      if (job.writes_output()) natgrad::WriteStandardOutput(c.usage);
      return 0;
    }
    if (!c.distributed) {
      job.RequireOneProcess(std::string(c.group) + (c.name ? std::string(" ") + c.name : ""),
                            "natgrad check, learn cartpole, report and reference mdp are "
                            "distributed");
    }
    // Buffer the output so that an error leaves nothing half-written on stdout.
    std::ostringstream out;
    const int code = c.run(rest, out);
    if (job.writes_output()) natgrad::WriteStandardOutput(out.str());
    return code;
  }
  throw std::invalid_argument(
      "unknown command '" + words[0] +
      (words.size() > 1 && !(help && words.size() == 2) ? " " + words[1] : "") +
      "' (see natgrad --help)");
}

}  // namespace

int main(int argc, char** argv) {
  natgrad::app::cli::WatchForInterrupts();
  const natgrad::app::cli::Job job;
  try {
    return Run(std::vector<std::string>(argv + 1, argv + argc), job);
  } catch (const std::invalid_argument& e) {
    // Bad input: every rank read the same input, or had the work sharing's agreed error.
    if (job.writes_output()) std::cerr << "natgrad: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    // Possibly this rank's alone: it ends the job rather than leave the others waiting.
    std::cerr << "natgrad: "
              << (job.size() > 1 ? "rank " + std::to_string(job.rank()) + ": " : std::string())
              << "internal error: " << e.what() << "\n";
    job.AbortOthers(1);
    return 1;
  }
}
