#include "arguments.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace natgrad::app::cli {
namespace {

double ParseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  // ERANGE also flags an underflow (1e-320 is read as a subnormal, 1e-400 as 0): those are
  // numbers; only an overflow to ±HUGE_VAL is not.
  const bool overflow = errno == ERANGE && std::abs(v) > 1.0;
  if (text.empty() || end != text.c_str() + text.size() || overflow || !std::isfinite(v)) {
    throw std::invalid_argument(flag + ": must be a finite number, got '" + text + "'");
  }
  return v;
}

// Digits, or a number that is an integer exactly ("1e6", "2.5e3": up to 2⁵³, where every
// integer is a double).
long long ParseInteger(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (!text.empty() && end == text.c_str() + text.size() && errno != ERANGE) return v;
  constexpr double kLargestExact = 9007199254740992.0;  // 2⁵³
  errno = 0;
  const double number = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(number) ||
      number != std::trunc(number) || std::abs(number) > kLargestExact) {
    throw std::invalid_argument(flag + ": must be an integer, got '" + text + "'");
  }
  return static_cast<long long>(number);
}

// The items of "v1,v2,...", each parsed by `parse`; `kind` names them in the refusal of an
// empty list or an empty last item.
template <typename Parse>
auto ParseList(const std::string& flag, const std::string& text, const char* kind,
               const Parse& parse) {
  std::vector<decltype(parse(flag, text))> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) values.push_back(parse(flag, item));
  if (values.empty() || text.back() == ',') {
    throw std::invalid_argument(flag + ": must be a comma-separated list of " + kind + ", got '" +
                                text + "'");
  }
  return values;
}

}  // namespace

Arguments::Arguments(const std::vector<std::string>& args, const std::set<std::string>& valued,
                     const std::set<std::string>& switches) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    // --flag=VALUE is --flag VALUE.
    const std::size_t equals = args[i].rfind("--", 0) == 0 ? args[i].find('=') : std::string::npos;
    const std::string flag = args[i].substr(0, equals);
    if (values_.count(flag)) throw std::invalid_argument(flag + ": given more than once");
    if (switches.count(flag)) {
      if (equals != std::string::npos) {
        throw std::invalid_argument(flag + ": takes no value, got '" + args[i] + "'");
      }
      values_[flag] = "";
    } else if (valued.count(flag)) {
      if (equals != std::string::npos) {
        values_[flag] = args[i].substr(equals + 1);
        continue;
      }
      if (i + 1 >= args.size()) throw std::invalid_argument(flag + ": needs a value");
      values_[flag] = args[++i];
    } else {
      throw std::invalid_argument("unknown argument '" + flag + "' (see --help)");
    }
  }
}

std::optional<std::string> Arguments::Text(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> Arguments::Number(const std::string& flag) const {
  const auto text = Text(flag);
  if (!text) return std::nullopt;
  return ParseNumber(flag, *text);
}

std::optional<std::uint64_t> Arguments::Seed() const {
  const auto text = Text("--seed");
  if (!text) return std::nullopt;
  std::uint64_t seed = 0;
  const char* const last = text->data() + text->size();
  const std::from_chars_result end = std::from_chars(text->data(), last, seed);
  if (text->empty() || end.ec != std::errc() || end.ptr != last) {
    throw std::invalid_argument("--seed: must be an integer in [0, 18446744073709551615], got '" +
                                *text + "'");
  }
  return seed;
}

std::optional<long long> Arguments::Integer(const std::string& flag) const {
  const auto text = Text(flag);
  if (!text) return std::nullopt;
  return ParseInteger(flag, *text);
}

std::optional<Eigen::VectorXd> Arguments::NumberList(const std::string& flag) const {
  const auto text = Text(flag);
  if (!text) return std::nullopt;
  const std::vector<double> values = ParseList(flag, *text, "numbers", ParseNumber);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), values.size());
}

std::optional<std::vector<long long>> Arguments::IntegerList(const std::string& flag) const {
  const auto text = Text(flag);
  if (!text) return std::nullopt;
  return ParseList(flag, *text, "integers", ParseInteger);
}

void ValidateAsFlags(const std::function<void()>& validate,
                     const std::map<std::string, std::string>& flags) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const auto& [field, flag] : flags) {
      if (message.rfind(field + ": ", 0) == 0) {
        throw std::invalid_argument(flag + message.substr(field.size()));
      }
    }
    throw;
  }
}

}  // namespace natgrad::app::cli
