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

void JsonWriter::NewLine() { out_ << '\n' << std::string(2 * levels_.size(), ' '); }

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
  } else if (!levels_.empty() && levels_.back().is_array) {
    if (!levels_.back().empty) out_ << ',';
    levels_.back().empty = false;
    NewLine();
  }
}

void JsonWriter::Open(char bracket, bool is_array) {
  BeforeValue();
  out_ << bracket;
  levels_.push_back({is_array});
}

void JsonWriter::Close(char bracket) {
  const bool empty = levels_.back().empty;
  levels_.pop_back();
  if (!empty) NewLine();
  out_ << bracket;
  if (levels_.empty()) out_ << '\n';
}

JsonWriter& JsonWriter::BeginObject() {
  Open('{', false);
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  Close('}');
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  Open('[', true);
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  Close(']');
  return *this;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  if (!levels_.back().empty) out_ << ',';
  levels_.back().empty = false;
  NewLine();
  Value(key);
  out_ << ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::Null() {
  BeforeValue();
  out_ << "null";
  return *this;
}

JsonWriter& JsonWriter::Value(double v) {
  BeforeValue();
  out_ << Number(v);
  return *this;
}

JsonWriter& JsonWriter::Value(long long v) {
  BeforeValue();
  out_ << v;
  return *this;
}

JsonWriter& JsonWriter::Value(bool v) {
  BeforeValue();
  out_ << (v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view v) {
  BeforeValue();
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
  BeforeValue();
  out_ << '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) out_ << (i > 0 ? ", " : "") << Number(v(i));
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::Value(const Eigen::MatrixXd& M) {
  BeforeValue();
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
