// Helpers of the file readers' tests: edit a valid document, and read the refusal it earns.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_

#include <sstream>
#include <stdexcept>
#include <string>

namespace natgrad::testing {

// `text` with its first occurrence of `from` replaced by `to`.
inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

// The std::invalid_argument message of parse(stream, source) on `text`, "" if it reads.
template <typename Parse>
std::string ErrorOf(Parse parse, const std::string& text, const std::string& source) {
  std::istringstream in(text);
  try {
    parse(in, source);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_
