#include "natgrad/math/exact_number.h"

#include <charconv>

namespace natgrad {

std::string FormatExactNumber(double v) {
  char text[32];
  char* end = std::to_chars(text, text + sizeof text, v).ptr;
  return std::string(text, end);
}

}  // namespace natgrad
