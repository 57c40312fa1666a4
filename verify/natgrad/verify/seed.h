// The seed of a verification run: the caller's default, or NATGRAD_SEED from the environment,
// the one variable that changes every statistical seed of natgrad's suite and of a user's
// checks at once (docs/verification.md). A run is replayed exactly by its seed.
#ifndef NATGRAD_VERIFY_SEED_H_
#define NATGRAD_VERIFY_SEED_H_

#include <cstdint>

namespace natgrad::verify {

// @throws std::invalid_argument naming NATGRAD_SEED and its value if it is set but is not a
//   whole number in [0, 2⁶⁴).
[[nodiscard]] std::uint64_t SeedFromEnvironment(std::uint64_t default_seed);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_SEED_H_
