#include "natgrad/verify/seed.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace natgrad::verify {

std::uint64_t SeedFromEnvironment(std::uint64_t default_seed) {
  const char* text = std::getenv("NATGRAD_SEED");
  if (!text) return default_seed;
  char* end = nullptr;
  errno = 0;
  const unsigned long long seed = std::strtoull(text, &end, 10);
  if (*text == '\0' || *end != '\0' || errno == ERANGE ||
      std::string(text).find('-') != std::string::npos) {
    throw std::invalid_argument(
        std::string("NATGRAD_SEED: must be a whole number in [0, 2^64), got '") + text + "'");
  }
  return seed;
}

}  // namespace natgrad::verify
