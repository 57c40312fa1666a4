#include "natgrad/math/option_checks.h"

#include <cmath>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

void RequireOptionAtLeast(const std::string& field, long long value, long long minimum) {
  if (value < minimum) {
    throw std::invalid_argument(field + ": must be >= " + std::to_string(minimum) + ", got " +
                                std::to_string(value));
  }
}

void RequireOptionPositive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(field + ": must be finite and > 0, got " + FormatNumber(value));
  }
}

void RequireOptionIn(const std::string& field, double value, double low, double high,
                     Bounds bounds) {
  const bool above = bounds == Bounds::kClosed ? value >= low : value > low;
  const bool below = bounds == Bounds::kOpen ? value < high : value <= high;
  if (!(above && below)) {
    std::string message = field + ": must lie in ";
    message += bounds == Bounds::kClosed ? "[" : "(";
    message += FormatNumber(low) + ", " + FormatNumber(high);
    message += bounds == Bounds::kOpen ? ")" : "]";
    throw std::invalid_argument(message + ", got " + FormatNumber(value));
  }
}

}  // namespace natgrad
