#include "fields_output.h"

#include <iomanip>
#include <type_traits>

#include "natgrad/io/json_writer.h"

namespace natgrad::cli {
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

}  // namespace

void WriteFields(const Fields& fields, bool json, std::ostream& out) {
  if (json) {
    WriteJson(fields, out);
  } else {
    WriteText(fields, out);
  }
}

}  // namespace natgrad::cli
