// Command-line argument parsing for the natgrad program: --flag VALUE (or --flag=VALUE) pairs
// and bare --flags, with values parsed strictly (an integer may be written as an exact number,
// "1e6"). Every error is a std::invalid_argument naming the flag, the
// value and the rule; main() turns it into exit code 2.
#ifndef NATGRAD_APP_CLI_ARGUMENTS_H_
#define NATGRAD_APP_CLI_ARGUMENTS_H_

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace natgrad::app::cli {

class Arguments {
 public:
  // Splits `args` into flags; `valued` take a value, `switches` take none.
  // @throws std::invalid_argument for an unknown flag, a repeated flag, a missing value or a
  //   positional argument, or a value given to a switch (--json=1).
  Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
            const std::set<std::string>& switches);

  bool Has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::optional<std::string> Text(const std::string& flag) const;
  std::optional<double> Number(const std::string& flag) const;
  std::optional<long long> Integer(const std::string& flag) const;
  // --seed S: an integer >= 0 (every command's seed).
  std::optional<std::uint64_t> Seed() const;
  // A comma-separated list of numbers, "v1,v2,...".
  std::optional<Eigen::VectorXd> NumberList(const std::string& flag) const;
  // A comma-separated list of integers, "n1,n2,...".
  std::optional<std::vector<long long>> IntegerList(const std::string& flag) const;

 private:
  std::map<std::string, std::string> values_;
};

// Runs an Options::Validate and, for a field that a flag sets, names the flag: the library's
// "noise_scale: must lie in [0, 1e+06], got -1" becomes "--noise-scale: …". `flags` maps the
// fields (as the library spells them, "learning.step") to their flags.
// @throws std::invalid_argument as `validate`.
void ValidateAsFlags(const std::function<void()>& validate,
                     const std::map<std::string, std::string>& flags);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_ARGUMENTS_H_
