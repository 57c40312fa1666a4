#include "natgrad/io/json_writer.h"

#include <cmath>
#include <cstdio>

namespace natgrad {

std::string JsonWriter::Number(double v) const {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void JsonWriter::Raw(std::string_view text) { out_ << text; }

JsonWriter& JsonWriter::BeginObject() {
  Raw("{");
  first_in_object_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  const bool empty = first_in_object_.back();
  first_in_object_.pop_back();
  if (!empty) out_ << '\n' << std::string(2 * first_in_object_.size(), ' ');
  out_ << '}';
  if (first_in_object_.empty()) out_ << '\n';
  return *this;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  if (!first_in_object_.back()) out_ << ',';
  first_in_object_.back() = false;
  out_ << '\n' << std::string(2 * first_in_object_.size(), ' ');
  Value(key);
  out_ << ": ";
  return *this;
}

JsonWriter& JsonWriter::Null() {
  Raw("null");
  return *this;
}

JsonWriter& JsonWriter::Value(double v) {
  Raw(Number(v));
  return *this;
}

JsonWriter& JsonWriter::Value(long long v) {
  Raw(std::to_string(v));
  return *this;
}

JsonWriter& JsonWriter::Value(bool v) {
  Raw(v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view v) {
  out_ << '"';
  for (const char c : v) {
    switch (c) {
      case '"': out_ << "\\\""; break;
      case '\\': out_ << "\\\\"; break;
      case '\n': out_ << "\\n"; break;
      case '\t': out_ << "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out_ << buffer;
        } else {
          out_ << c;
        }
    }
  }
  out_ << '"';
  return *this;
}

JsonWriter& JsonWriter::Value(const Eigen::VectorXd& v) {
  out_ << '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) out_ << (i > 0 ? ", " : "") << Number(v(i));
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::Value(const Eigen::MatrixXd& M) {
  out_ << '[';
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out_ << (i > 0 ? ", " : "") << '[';
    for (Eigen::Index j = 0; j < M.cols(); ++j) out_ << (j > 0 ? ", " : "") << Number(M(i, j));
    out_ << ']';
  }
  out_ << ']';
  return *this;
}

}  // namespace natgrad
