// The message of the std::invalid_argument a call throws: tests compare refusals word for word
// without hand-written try/catch blocks.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_REFUSAL_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_REFUSAL_H_

#include <stdexcept>
#include <string>

namespace natgrad::testing {

// what() of the std::invalid_argument that call() throws; "" if it returns. Any other
// exception propagates (and fails the test).
template <typename Call>
std::string RefusalOf(const Call& call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_REFUSAL_H_
