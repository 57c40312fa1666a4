#include "natgrad/io/json_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

namespace natgrad {
namespace {

// Locates a syntax error that simdjson (which reports no position) found: nlohmann-json's SAX
// parser, iterative like simdjson's, reads the text again only in this case and reports
// "at line L, column C: <what>"; empty if it accepts the text.
class SyntaxErrorLocator : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string message;
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    message = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 4: ..."
    const std::size_t at = message.find(" at line ");
    message = at == std::string::npos ? message : message.substr(at + 1);
    return false;
  }
};

// The text safe to print on a terminal: control characters (C0, DEL and C1, which terminals
// may take for escape sequences), NUL (which would end the message) and bytes that are not
// UTF-8 as \xNN; everything else as it is.
std::string Printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const std::size_t length = byte < 0x80                   ? 1
                               : byte >= 0xC2 && byte < 0xE0 ? 2
                               : byte >= 0xE0 && byte < 0xF0 ? 3
                               : byte >= 0xF0 && byte < 0xF5 ? 4
                                                             : 0;
    bool printable = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; printable && k < length; ++k) {
      printable = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (length == 1) printable = byte >= 0x20 && byte != 0x7F;
    if (length == 2 && printable)
      printable = byte != 0xC2 || static_cast<unsigned char>(text[i + 1]) >= 0xA0;
    if (printable) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    char escaped[5];
    std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
    out += escaped;
    ++i;
  }
  return out;
}

std::string LocateSyntaxError(const simdjson::padded_string& text) {
  SyntaxErrorLocator locator;
  nlohmann::json::sax_parse(text.data(), text.data() + text.size(), &locator);
  return Printable(locator.message);
}

// The first number literal of valid syntax that no double or 64-bit integer holds, with its
// place and the rule it breaks ("" if none): the parser's own words for it are jargon.
std::string DescribeUnreadableNumber(std::string_view text) {
  int line = 1, column = 1;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i, ++column) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 0;
      continue;
    }
    if (in_string) {
      in_string = escaped || c != '"';
      escaped = !escaped && c == '\\';
      continue;
    }
    if (c == '"') in_string = true;
    if (c != '-' && (c < '0' || c > '9')) continue;
    const std::size_t end = text.find_first_not_of("+-0123456789.eE", i);
    const std::string literal(text.substr(i, end == std::string_view::npos ? end : end - i));
    // The number is the literal's longest readable prefix ("1e999" of "1e999.5"); "-" and
    // "--5" read as none, and are syntax errors, said elsewhere.
    const std::string at =
        "at line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
    if (literal.find_first_of(".eE") == std::string::npos) {
      std::int64_t signed_value = 0;
      std::uint64_t unsigned_value = 0;
      const char* first = literal.data();
      const char* last = first + literal.size();
      const std::from_chars_result read = literal[0] == '-'
                                              ? std::from_chars(first, last, signed_value)
                                              : std::from_chars(first, last, unsigned_value);
      if (read.ec == std::errc::result_out_of_range) {
        return at + Printable(std::string_view(first, read.ptr)) +
               " is a whole number past 64 bits (they lie in [-9223372036854775808, "
               "18446744073709551615]; write larger ones with an exponent, e.g. 1.8e19)";
      }
    } else {
      errno = 0;
      char* read_to = nullptr;
      const double value = std::strtod(literal.c_str(), &read_to);
      if (errno == ERANGE && std::isinf(value)) {
        return at + Printable(std::string_view(literal.c_str(), read_to)) +
               " lies past the range of double precision (magnitudes up to 1.8e308)";
      }
    }
    column += static_cast<int>(literal.size()) - 1;
    i += literal.size() - 1;
  }
  return "";
}

[[noreturn]] void FailToRead(const std::string& source, const std::string& what,
                             const std::string& reason) {
  throw std::invalid_argument(source + ": cannot read the " + what + ": " + reason);
}

}  // namespace

std::string JsonValue::Path() const {
  if (!parent_) return "the document";
  const std::string above = parent_->parent_ ? parent_->Path() : "";
  if (key_.empty()) return above + "[" + std::to_string(index_) + "]";
  return above.empty() ? Printable(key_) : above + "." + Printable(key_);
}

void JsonValue::Fail(const std::string& rule) const {
  throw std::invalid_argument(Path() + ": " + rule);
}

std::string JsonValue::TypeName() const {
  switch (element_.type()) {
    case simdjson::dom::element_type::ARRAY: return "an array";
    case simdjson::dom::element_type::OBJECT: return "an object";
    case simdjson::dom::element_type::STRING: {
      const std::string_view text = element_.get_string().value_unsafe();
      return "the string \"" + std::string(text.substr(0, 40)) + (text.size() > 40 ? "…" : "") +
             "\"";
    }
    case simdjson::dom::element_type::BOOL:
      return element_.get_bool().value_unsafe() ? "true" : "false";
    case simdjson::dom::element_type::NULL_VALUE: return "null";
    default: return "a number";
  }
}

double JsonValue::Number() const {
  switch (element_.type()) {
    case simdjson::dom::element_type::DOUBLE: return element_.get_double().value_unsafe();
    case simdjson::dom::element_type::INT64:
      return static_cast<double>(element_.get_int64().value_unsafe());
    case simdjson::dom::element_type::UINT64:
      return static_cast<double>(element_.get_uint64().value_unsafe());
    default: Fail("must be a number, got " + TypeName());
  }
}

long long JsonValue::Index(long long limit) const {
  const double v = Number();
  if (!(v >= 0.0 && v < static_cast<double>(limit) &&
        v == static_cast<double>(static_cast<long long>(v)))) {
    std::ostringstream got;
    got.precision(17);
    got << v;
    Fail("must be a whole number in [0, " + std::to_string(limit) + "), got " + got.str());
  }
  return static_cast<long long>(v);
}

simdjson::dom::array JsonValue::AsArray() const {
  if (!element_.is_array()) Fail("must be an array, got " + TypeName());
  return element_.get_array().value_unsafe();
}

std::size_t JsonValue::ArraySize() const { return AsArray().size(); }

std::vector<double> JsonValue::Numbers() const {
  std::vector<double> values;
  values.reserve(ArraySize());
  ForEachEntry([&values](const JsonValue& entry) { values.push_back(entry.Number()); });
  if (values.empty()) Fail("must be a non-empty array of numbers, got []");
  return values;
}

Eigen::MatrixXd JsonValue::Matrix() const {
  const std::size_t rows = ArraySize();
  if (rows == 0) Fail("must be a non-empty array of rows, got []");
  Eigen::MatrixXd M;
  ForEachEntry([&](const JsonValue& row) {
    const std::vector<double> values = row.Numbers();
    if (M.size() == 0) M.resize(static_cast<Eigen::Index>(rows), values.size());
    if (static_cast<Eigen::Index>(values.size()) != M.cols()) {
      Fail("rows must have equal length, row 0 has " + std::to_string(M.cols()) + " entries, row " +
           std::to_string(row.index_) + " has " + std::to_string(values.size()));
    }
    M.row(static_cast<Eigen::Index>(row.index_)) =
        Eigen::Map<const Eigen::RowVectorXd>(values.data(), M.cols());
  });
  return M;
}

JsonObject JsonValue::Object(std::initializer_list<std::string_view> allowed) const {
  if (!element_.is_object()) Fail("must be a JSON object, got " + TypeName());
  const simdjson::dom::object object = element_.get_object().value_unsafe();
  std::vector<std::string_view> seen;
  for (const simdjson::dom::key_value_pair field : object) {
    const JsonValue value(field.value, this, field.key);
    if (std::find(allowed.begin(), allowed.end(), field.key) == allowed.end()) {
      std::string keys;
      for (std::string_view k : allowed) keys += (keys.empty() ? "" : ", ") + std::string(k);
      value.Fail("unknown key (the keys are " + keys + ")");
    }
    if (std::find(seen.begin(), seen.end(), field.key) != seen.end()) {
      value.Fail("key given twice (each key once)");
    }
    seen.push_back(field.key);
  }
  return JsonObject(*this, object);
}

std::optional<JsonValue> JsonObject::Find(std::string_view key) const {
  simdjson::dom::element element;
  if (object_.at_key(key).get(element) != simdjson::SUCCESS) return std::nullopt;
  return JsonValue(element, &value_, key);
}

JsonValue JsonObject::Require(std::string_view key) const {
  std::optional<JsonValue> value = Find(key);
  if (!value) {
    // The missing key's path, as if it were there.
    JsonValue(simdjson::dom::element(), &value_, key).Fail("required key is missing");
  }
  return *value;
}

simdjson::dom::element ParseJsonRoot(simdjson::dom::parser& parser,
                                     const simdjson::padded_string& text) {
  if (parser.allocate(std::max<std::size_t>(text.size(), 64), kMaxJsonDepth) != simdjson::SUCCESS) {
    throw std::bad_alloc();
  }
  // A UTF-8 byte-order mark, which editors on some systems write, is not JSON but not an error.
  constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
  const std::size_t skip = std::string_view(text.data(), text.size()).starts_with(kByteOrderMark)
                               ? kByteOrderMark.size()
                               : 0;
  simdjson::dom::element root;
  // The text after the mark keeps the padded string's padding behind it.
  const simdjson::error_code error =
      parser.parse(text.data() + skip, text.size() - skip, false).get(root);
  if (error == simdjson::SUCCESS) return root;
  if (error == simdjson::DEPTH_ERROR) {
    throw std::invalid_argument("malformed JSON: nested deeper than " +
                                std::to_string(kMaxJsonDepth) +
                                " levels (natgrad's formats need 3)");
  }
  if (error == simdjson::EMPTY) throw std::invalid_argument("malformed JSON: the file is empty");
  if (error == simdjson::NUMBER_ERROR || error == simdjson::NUMBER_OUT_OF_RANGE) {
    const std::string number = DescribeUnreadableNumber(std::string_view(text.data(), text.size()));
    if (!number.empty()) throw std::invalid_argument("unreadable number " + number);
  }
  const std::string located = LocateSyntaxError(text);
  throw std::invalid_argument(
      "malformed JSON " +
      (located.empty() ? std::string(": ") + simdjson::error_message(error) : located));
}

namespace {

[[noreturn]] void FailTooLong(const std::string& source, const JsonInput& input) {
  FailToRead(source, input.what,
             "longer than the " + std::to_string(input.max_bytes >> 20) + " MiB a " + input.what +
                 " may have");
}

// Whether a text that starts so can still be JSON: its first character after white space
// starts a value (then the parser, given the whole text, says what is wrong with it).
bool MayBeJson(const std::string& start) {
  const std::size_t first = start.find_first_not_of(" \t\r\n");
  return first == std::string::npos ||
         std::string_view("{[\"-0123456789tfn").find(start[first]) != std::string_view::npos;
}

// Chunks from `read(into, size)` (0 at the end) until the end, max_bytes, or a first chunk that
// cannot start a JSON value.
template <typename Read>
simdjson::padded_string ReadChunks(const std::string& source, const JsonInput& input, Read read) {
  std::string grown;
  char chunk[1 << 16];
  while (const std::size_t got = read(chunk, sizeof chunk)) {
    grown.append(chunk, got);
    if (grown.size() > input.max_bytes) FailTooLong(source, input);
    if (!MayBeJson(grown)) break;
  }
  return simdjson::padded_string(grown);
}

}  // namespace

simdjson::padded_string ReadWholeStream(std::istream& in, const std::string& source,
                                        const JsonInput& input) {
  simdjson::padded_string text = ReadChunks(source, input, [&in](char* into, std::size_t size) {
    in.read(into, static_cast<std::streamsize>(size));
    return static_cast<std::size_t>(in.gcount());
  });
  if (in.bad()) FailToRead(source, input.what, "read error");
  return text;
}

simdjson::padded_string ReadWholeFile(const std::string& path, const JsonInput& input) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) FailToRead(path, input.what, std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  // Up to `size` bytes into `into`, fewer only at the end of the file.
  const auto read_into = [&](char* into, std::size_t size) {
    std::size_t filled = 0;
    while (filled < size) {
      const ssize_t got = ::read(fd, into + filled, size - filled);
      if (got == 0) break;
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) FailToRead(path, input.what, std::strerror(errno));
      filled += static_cast<std::size_t>(got);
    }
    return filled;
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0) FailToRead(path, input.what, std::strerror(errno));
  if (S_ISDIR(info.st_mode)) FailToRead(path, input.what, "it is a directory");
  // A regular file of size 0 may still have content: /proc's files give their size as 0.
  if (S_ISREG(info.st_mode) && info.st_size > 0) {  // straight into the parser's padded buffer
    if (static_cast<std::uintmax_t>(info.st_size) > input.max_bytes) FailTooLong(path, input);
    simdjson::padded_string text(static_cast<std::size_t>(info.st_size));
    if (read_into(text.data(), text.size()) != text.size()) {
      FailToRead(path, input.what, "the file changed while it was read");
    }
    return text;
  }
  return ReadChunks(path, input, read_into);  // a pipe or device: its size is known at its end
}

}  // namespace natgrad
