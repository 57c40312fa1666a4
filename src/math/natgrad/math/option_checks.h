// The checks of every Options::Validate (after Ceres' Solver::Options::IsValid): each throws
// std::invalid_argument "<field>: <rule>, got <value>" with the field spelled as in the struct,
// and a nested struct's refusals carry the member's name ("nac.lambda: must lie in [0, 1],
// got 2"), so a caller can say which setting to change.
#ifndef NATGRAD_MATH_OPTION_CHECKS_H_
#define NATGRAD_MATH_OPTION_CHECKS_H_

#include <stdexcept>
#include <string>

namespace natgrad {

enum class Bounds { kClosed, kOpenBelow, kOpen };  // [low, high], (low, high], (low, high)

// "<field>: must be >= minimum".
void RequireOptionAtLeast(const std::string& field, long long value, long long minimum);
// "<field>: must be finite and > 0".
void RequireOptionPositive(const std::string& field, double value);
// "<field>: must lie in [low, high]" (or the open forms).
void RequireOptionIn(const std::string& field, double value, double low, double high,
                     Bounds bounds = Bounds::kClosed);

// Runs a member's Validate(), its refusal's field prefixed with "<member>.".
template <typename Validate>
void ValidateMember(const std::string& member, const Validate& validate) {
  try {
    validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(member + "." + e.what());
  }
}

}  // namespace natgrad

#endif  // NATGRAD_MATH_OPTION_CHECKS_H_
