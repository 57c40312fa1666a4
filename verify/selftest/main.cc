// natgrad-selftest: natgrad's checks of itself (natgrad/verify/rapidcheck/self_checks.h) against
// the library this program was linked with, on this machine, with one line per family.
//
//   natgrad-selftest [--seed S] [--cases N] [--family F]
//
// --seed: RapidCheck's seed (default NATGRAD_SEED, else 20261214: the suite's); --cases: cases
// a check (default 200); --family: only that family's checks. Exit 0 if every check passed, 1
// if one failed (its shrunk case and report follow its line), 2 for bad arguments or an output
// that cannot be written.
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/io/standard_output.h"
#include "natgrad/verify/rapidcheck/self_checks.h"
#include "natgrad/verify/seed.h"

namespace {

struct Options {
  std::uint64_t seed = 20261214;
  int cases = 200;
  std::string family;  // empty: all
};

// A whole number in [minimum, maximum], or a message naming the flag.
template <class T>
T WholeNumber(const std::string& flag, const std::string& text, T minimum, T maximum) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || value < minimum ||
      value > maximum) {
    throw std::invalid_argument(flag + ": must be a whole number in [" + std::to_string(minimum) +
                                ", " + std::to_string(maximum) + "], got '" + text + "'");
  }
  return value;
}

Options Parse(const std::vector<std::string>& args) {
  Options o;
  o.seed = natgrad::verify::SeedFromEnvironment(o.seed);
  for (std::size_t i = 0; i < args.size(); i += 2) {
    const std::string& flag = args[i];
    if (flag != "--seed" && flag != "--cases" && flag != "--family") {
      throw std::invalid_argument(flag + ": unknown flag (--seed, --cases, --family)");
    }
    if (i + 1 == args.size()) throw std::invalid_argument(flag + ": needs a value");
    const std::string& value = args[i + 1];
    if (flag == "--seed") {
      o.seed = WholeNumber<std::uint64_t>(flag, value, 0, UINT64_MAX);
    } else if (flag == "--cases") {
      o.cases = WholeNumber(flag, value, 1, 1'000'000);
    } else {
      o.family = value;
    }
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<natgrad::verify::SelfCheck> checks = natgrad::verify::SelfChecks();
  try {
    options = Parse(std::vector<std::string>(argv + 1, argv + argc));
    if (!options.family.empty()) {
      std::erase_if(checks, [&](const auto& c) { return c.family != options.family; });
      if (checks.empty()) {
        throw std::invalid_argument("--family: no checks of family '" + options.family +
                                    "' (lq-finite, lq-discounted, mdp-finite, mdp-discounted)");
      }
    }
  } catch (const std::exception& e) {
    std::cerr << "natgrad-selftest: " << e.what() << "\n";
    return 2;
  }

  // RapidCheck announces its configuration when it first reads it: make that the run's own.
  std::string params = "seed=" + std::to_string(options.seed);
  params += " max_success=" + std::to_string(options.cases);
  setenv("RC_PARAMS", params.c_str(), 1);

  // Per family: checks run and passed, cases, verdict tags; failures in full after the line.
  struct Family {
    int checks = 0, passed = 0, cases = 0;
    std::map<std::string, int> verdicts;
    std::vector<std::string> failures;
  };
  std::vector<std::string> order;
  std::map<std::string, Family> families;
  for (const auto& check : checks) {
    if (!families.count(check.family)) order.push_back(check.family);
    Family& f = families[check.family];
    const natgrad::verify::SelfCheckResult r =
        natgrad::verify::RunSelfCheck(check, options.seed, options.cases);
    ++f.checks;
    f.cases += r.cases;
    if (r.passed) {
      ++f.passed;
      for (const auto& [tag, count] : r.verdicts) f.verdicts[tag] += count;
    } else {
      f.failures.push_back(check.claim + "\n" + r.failure);
    }
  }
  int failed = 0;
  std::ostringstream report;
  for (const std::string& name : order) {
    const Family& f = families[name];
    report << (f.failures.empty() ? "ok    " : "FAIL  ") << name << ": " << f.passed << " of "
           << f.checks << " checks passed, " << f.cases << " cases";
    if (!f.verdicts.empty()) {
      report << " (verdicts:";
      for (const auto& [tag, count] : f.verdicts) report << " " << count << " " << tag;
      report << ")";
    }
    report << "\n";
    for (const std::string& failure : f.failures) report << "  failed: " << failure << "\n";
    failed += static_cast<int>(f.failures.size());
  }
  report << "natgrad-selftest: " << (failed == 0 ? "passed" : "FAILED") << ", seed " << options.seed
         << ", " << options.cases
         << " cases a check; false-failure rate of the statistical checks 1e-4 in all\n";
  try {
    natgrad::WriteStandardOutput(report.str());
  } catch (const std::invalid_argument& e) {
    std::cerr << "natgrad-selftest: " << e.what() << "\n";
    return 2;
  }
  return failed == 0 ? 0 : 1;
}
