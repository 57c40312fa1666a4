// The seed of a statistical test: its fixed default, or NATGRAD_SEED from the environment,
// which changes every statistical test's seed at once (docs/verification.md).
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_SEED_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_SEED_H_

#include <cstdint>
#include <cstdlib>

namespace natgrad::testing {

inline std::uint64_t SeedFromEnvironment(std::uint64_t default_seed) {
  const char* text = std::getenv("NATGRAD_SEED");
  return text ? std::strtoull(text, nullptr, 10) : default_seed;
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_SEED_H_
