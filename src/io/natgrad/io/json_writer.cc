#include "natgrad/io/json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace natgrad {
namespace {

template <typename Integer>
void AppendInteger(std::string& buffer, Integer v) {
  char digits[24];
  const std::to_chars_result end = std::to_chars(digits, digits + sizeof digits, v);
  buffer.append(digits, end.ptr);
}

constexpr std::size_t kBlock = 64 * 1024;

}  // namespace

void JsonWriter::Number(double v) {
  if (!std::isfinite(v)) {
    buffer_ += "null";
    return;
  }
  char digits[32];
  const std::to_chars_result end = std::to_chars(digits, digits + sizeof digits, v);
  buffer_.append(digits, end.ptr);
}

void JsonWriter::Flush() {
  out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
  buffer_.clear();
}

void JsonWriter::FlushIfFull() {
  if (buffer_.size() >= kBlock) Flush();
}

void JsonWriter::NewLine() {
  buffer_ += '\n';
  buffer_.append(2 * levels_.size(), ' ');
}

void JsonWriter::BeforeValue() {
  FlushIfFull();
  if (after_key_) {
    after_key_ = false;
  } else if (!levels_.empty() && levels_.back().is_array) {
    if (!levels_.back().empty) buffer_ += ',';
    levels_.back().empty = false;
    NewLine();
  }
}

void JsonWriter::Open(char bracket, bool is_array) {
  BeforeValue();
  buffer_ += bracket;
  levels_.push_back({is_array});
}

void JsonWriter::Close(char bracket) {
  const bool empty = levels_.back().empty;
  levels_.pop_back();
  if (!empty) NewLine();
  buffer_ += bracket;
  if (levels_.empty()) {
    buffer_ += '\n';
    Flush();
  }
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
  if (!levels_.back().empty) buffer_ += ',';
  levels_.back().empty = false;
  NewLine();
  Value(key);
  buffer_ += ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::Null() {
  BeforeValue();
  buffer_ += "null";
  return *this;
}

JsonWriter& JsonWriter::Value(double v) {
  BeforeValue();
  Number(v);
  return *this;
}

JsonWriter& JsonWriter::Value(long long v) {
  BeforeValue();
  AppendInteger(buffer_, v);
  return *this;
}

JsonWriter& JsonWriter::Value(std::uint64_t v) {
  BeforeValue();
  AppendInteger(buffer_, v);
  return *this;
}

JsonWriter& JsonWriter::Value(bool v) {
  BeforeValue();
  buffer_ += v ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view v) {
  BeforeValue();
  buffer_ += '"';
  for (const char c : v) {
    switch (c) {
      case '"': buffer_ += "\\\""; break;
      case '\\': buffer_ += "\\\\"; break;
      case '\n': buffer_ += "\\n"; break;
      case '\t': buffer_ += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          buffer_ += escaped;
        } else {
          buffer_ += c;
        }
    }
  }
  buffer_ += '"';
  return *this;
}

JsonWriter& JsonWriter::Value(const Eigen::VectorXd& v) {
  BeforeValue();
  buffer_ += '[';
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) buffer_ += ", ";
    Number(v(i));
  }
  buffer_ += ']';
  return *this;
}

JsonWriter& JsonWriter::Value(const Eigen::MatrixXd& M) {
  BeforeValue();
  buffer_ += '[';
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (i > 0) buffer_ += ", ";
    buffer_ += '[';
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      if (j > 0) buffer_ += ", ";
      Number(M(i, j));
    }
    buffer_ += ']';
    FlushIfFull();
  }
  buffer_ += ']';
  return *this;
}

}  // namespace natgrad
