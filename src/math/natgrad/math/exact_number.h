// The shortest decimal form of a double that reads back to the same double (std::to_chars), for
// messages and commands that must replay a value exactly.
#ifndef NATGRAD_MATH_EXACT_NUMBER_H_
#define NATGRAD_MATH_EXACT_NUMBER_H_

#include <string>

namespace natgrad {

std::string FormatExactNumber(double v);

}  // namespace natgrad

#endif  // NATGRAD_MATH_EXACT_NUMBER_H_
