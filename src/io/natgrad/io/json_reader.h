// Strict reading of natgrad's JSON input files on simdjson's DOM parser (measured the fastest
// of the Debian JSON libraries on a 10⁶-state MDP file, docs/benchmarks.md). The rules:
// documents nest at most kMaxJsonDepth levels (the parser refuses deeper ones without
// recursing); a number is wanted where a number is expected (the string "1" is refused);
// an object may not repeat a key or carry a key the format does not know. Every error is a
// std::invalid_argument naming the field by its path (e.g. "A[1][0]") and the rule it broke.
//
// Internal to natgrad's file readers (mdp_file.h, system_file.h): not installed.
#ifndef NATGRAD_IO_JSON_READER_H_
#define NATGRAD_IO_JSON_READER_H_

#include <cstddef>
#include <initializer_list>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <simdjson.h>

namespace natgrad {

// natgrad's formats nest three levels deep (an object of arrays of rows).
inline constexpr std::size_t kMaxJsonDepth = 32;

class JsonObject;

// One value of a parsed document and where it sits in it. A value refers to its parent for
// its path, so it must not outlive the value it was taken from.
class JsonValue {
 public:
  explicit JsonValue(simdjson::dom::element element) : element_(element) {}

  // "A[1][0]", "transitions[5]", or "the document" for the root.
  std::string Path() const;

  // A finite number (JSON has no NaN or infinity; integers are converted exactly up to 2⁵³).
  double Number() const;
  // A whole number in [0, limit).
  long long Index(long long limit) const;
  // A non-empty array of numbers.
  std::vector<double> Numbers() const;
  // A non-empty array of non-empty rows of equal length, as a matrix.
  Eigen::MatrixXd Matrix() const;

  // The number of entries of an array. @throws if the value is not an array.
  std::size_t ArraySize() const;
  // Calls visit(JsonValue) for each entry of an array, in order.
  template <typename Visit>
  void ForEachEntry(Visit visit) const {
    std::size_t index = 0;
    for (simdjson::dom::element entry : AsArray()) visit(JsonValue(entry, this, index++));
  }

  // The value as an object whose keys are all in `allowed` and appear once each.
  JsonObject Object(std::initializer_list<std::string_view> allowed) const;

  // @throws std::invalid_argument "<path>: <rule>".
  [[noreturn]] void Fail(const std::string& rule) const;

 private:
  friend class JsonObject;
  JsonValue(simdjson::dom::element element, const JsonValue* parent, std::size_t index)
      : element_(element), parent_(parent), index_(index) {}
  JsonValue(simdjson::dom::element element, const JsonValue* parent, std::string_view key)
      : element_(element), parent_(parent), key_(key) {}
  simdjson::dom::array AsArray() const;
  std::string TypeName() const;

  simdjson::dom::element element_;
  const JsonValue* parent_ = nullptr;
  std::size_t index_ = 0;
  std::string_view key_;  // empty for an array entry or the root
};

// An object whose keys were checked against its format.
class JsonObject {
 public:
  // @throws std::invalid_argument "<key>: required key is missing".
  JsonValue Require(std::string_view key) const;
  std::optional<JsonValue> Find(std::string_view key) const;

 private:
  friend class JsonValue;
  JsonObject(const JsonValue& value, simdjson::dom::object object)
      : value_(value), object_(object) {}
  const JsonValue& value_;
  simdjson::dom::object object_;
};

// Parses a whole document and converts its root with `convert(const JsonValue&)`; any
// std::invalid_argument is rethrown with "<source>: " in front. Syntax errors give the line
// and column.
template <typename Convert>
auto ParseJson(const simdjson::padded_string& text, const std::string& source, Convert convert);

// What is read, for messages ("system file"), and the most bytes a valid one may have: each
// format states its bound (docs/system-file.md, docs/mdp-file.md), so that /dev/zero or an
// endless pipe is refused by name instead of filling the memory.
struct JsonInput {
  const char* what;
  std::size_t max_bytes;
};

// The text of a whole stream, or of a file, padded for the parser. A stream or a non-regular
// file whose first character after white space cannot start a JSON value (/dev/zero's NUL) is
// read no further: the parser then reports the syntax error where it is.
// @throws std::invalid_argument "<source>: cannot read the <what>: <reason>" for a missing or
//   unreadable file, a directory, a read error or more than max_bytes.
simdjson::padded_string ReadWholeStream(std::istream& in, const std::string& source,
                                        const JsonInput& input);
simdjson::padded_string ReadWholeFile(const std::string& path, const JsonInput& input);

// --- implementation ---

// @throws std::invalid_argument "malformed JSON at line L, column C: <reason>", or the
//   nesting limit.
simdjson::dom::element ParseJsonRoot(simdjson::dom::parser& parser,
                                     const simdjson::padded_string& text);

template <typename Convert>
auto ParseJson(const simdjson::padded_string& text, const std::string& source, Convert convert) {
  try {
    simdjson::dom::parser parser;
    const JsonValue root(ParseJsonRoot(parser, text));
    return convert(root);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

}  // namespace natgrad

#endif  // NATGRAD_IO_JSON_READER_H_
