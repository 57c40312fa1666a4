#include "fields_output.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <stdexcept>
#include <type_traits>

#include "natgrad/io/json_writer.h"

namespace natgrad::app::cli {
namespace {

void WriteJson(const Fields& fields, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject();
  for (const auto& [key, field] : fields) {
    json.Key(key);
    std::visit(
        [&json](const auto& v) {
          if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::nullptr_t>) {
            json.Null();
          } else {
            json.Value(v);
          }
        },
        field);
  }
  json.EndObject();
}

void WriteText(const Fields& fields, std::ostream& out) {
  const Eigen::IOFormat matrix(Eigen::StreamPrecision, 0, "  ", "\n", "    ", "", "", "");
  out << std::setprecision(10);
  for (const auto& [key, field] : fields) {
    out << key << ":";
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::nullptr_t>) {
            out << " null\n";
          } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
            out << " " << v.transpose().format(Eigen::IOFormat(10, 0, "  ")) << "\n";
          } else if constexpr (std::is_same_v<T, Eigen::MatrixXd>) {
            out << "\n" << v.format(matrix) << "\n";
          } else {
            out << " " << v << "\n";
          }
        },
        field);
  }
}

// A number that overflowed (costs of 1e307 give J = inf and ∇J = NaN) is never printed as if it
// were a result: the run fails naming the field.
void RequireFiniteNumbers(const Fields& fields) {
  for (const auto& [key, field] : fields) {
    const bool finite = std::visit(
        [](const auto& value) {
          using T = std::decay_t<decltype(value)>;
          if constexpr (std::is_same_v<T, double>) return std::isfinite(value);
          if constexpr (std::is_same_v<T, Eigen::VectorXd> || std::is_same_v<T, Eigen::MatrixXd>) {
            return value.allFinite();
          }
          return true;
        },
        field);
    if (!finite) {
      throw std::invalid_argument(key +
                                  ": not finite: it overflows double precision (scale the costs, "
                                  "noise or horizon down)");
    }
  }
}

}  // namespace

void WriteFields(const Fields& fields, bool json, std::ostream& out) {
  if (json) {
    WriteJson(fields, out);
  } else {
    WriteText(fields, out);
  }
}

Fields ComputeFields(const LazyFields& fields, const std::optional<std::string>& names) {
  std::set<std::string> wanted;
  if (names) {
    for (std::size_t start = 0;;) {
      const std::size_t comma = names->find(',', start);
      wanted.insert(names->substr(start, comma == std::string::npos ? comma : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    std::string known;
    for (const auto& [key, field] : fields) known += (known.empty() ? "" : ", ") + key;
    for (const std::string& name : wanted) {
      const bool found =
          std::any_of(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; });
      if (!found) {
        throw std::invalid_argument("--fields: unknown field '" + name + "'; known: " + known);
      }
    }
  }
  Fields computed;
  for (const auto& [key, compute] : fields) {
    if (names && !wanted.contains(key)) continue;
    try {
      computed.emplace_back(key, compute());
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(key + ": " + e.what());
    }
  }
  RequireFiniteNumbers(computed);
  return computed;
}

}  // namespace natgrad::app::cli
