// Helpers of the file readers' tests: edit a valid document, and read the refusal it earns.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_

#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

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

// One edit of a valid document and the refusal it must earn, word for word.
struct Edit {
  std::string from, to, message;
};

template <typename Parse>
void ExpectRefusals(Parse parse, const std::string& valid, const std::string& source,
                    std::initializer_list<Edit> edits) {
  for (const Edit& e : edits) {
    EXPECT_EQ(ErrorOf(parse, Replace(valid, e.from, e.to), source), e.message)
        << "'" << e.from << "' -> '" << e.to << "'";
  }
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_DOCUMENT_ERRORS_H_
