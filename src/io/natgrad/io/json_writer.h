// A small streaming JSON writer for the CLI's --json output: objects and arrays of objects are
// indented one entry a line, arrays of numbers (vectors, matrices) stay on one line; numbers
// are printed in the shortest form that reads back to the same double (std::to_chars),
// non-finite numbers as null. The caller pairs every Key with one value (or Begin…), and every
// Begin with its End. Output is gathered in a buffer and handed to the stream in blocks of
// 64 KiB, when the outermost value closes, and on destruction (docs/benchmarks.md: 75 MB/s
// through the stream a number at a time before).
#ifndef NATGRAD_IO_JSON_WRITER_H_
#define NATGRAD_IO_JSON_WRITER_H_

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace natgrad {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  ~JsonWriter() { Flush(); }
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& Null();
  JsonWriter& Value(double v);
  JsonWriter& Value(long long v);
  JsonWriter& Value(std::uint64_t v);  // seeds: every one of 0 … 2⁶⁴ − 1 as it is
  JsonWriter& Value(int v) { return Value(static_cast<long long>(v)); }
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view v);
  JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
  JsonWriter& Value(const Eigen::VectorXd& v);  // [v0, v1, ...]
  JsonWriter& Value(const Eigen::MatrixXd& M);  // [[row 0], [row 1], ...]

 private:
  struct Level {
    bool is_array;
    bool empty = true;
  };
  void BeforeValue();  // the comma and line break of an array element
  void Open(char bracket, bool is_array);
  void Close(char bracket);
  void NewLine();
  void Number(double v);
  void Flush();
  void FlushIfFull();

  std::ostream& out_;
  std::string buffer_;
  std::vector<Level> levels_;
  bool after_key_ = false;
};

}  // namespace natgrad

#endif  // NATGRAD_IO_JSON_WRITER_H_
