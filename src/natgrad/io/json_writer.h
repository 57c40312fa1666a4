// A small streaming JSON writer for the CLI's --json output: objects (possibly nested) are
// indented one key a line, arrays of numbers stay on one line; the caller pairs every Key with
// one Value or BeginObject, and Begin with End; numbers are printed with 17 significant digits
// (round-trip exact), non-finite numbers as null.
#ifndef NATGRAD_IO_JSON_WRITER_H_
#define NATGRAD_IO_JSON_WRITER_H_

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace natgrad {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& Key(std::string_view key);
  JsonWriter& Null();
  JsonWriter& Value(double v);
  JsonWriter& Value(long long v);
  JsonWriter& Value(int v) { return Value(static_cast<long long>(v)); }
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view v);
  JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
  JsonWriter& Value(const Eigen::VectorXd& v);  // [v0, v1, ...]
  JsonWriter& Value(const Eigen::MatrixXd& M);  // [[row 0], [row 1], ...]

 private:
  void Raw(std::string_view text);
  std::string Number(double v) const;

  std::ostream& out_;
  std::vector<bool> first_in_object_;
};

}  // namespace natgrad

#endif  // NATGRAD_IO_JSON_WRITER_H_
