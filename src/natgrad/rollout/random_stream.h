// Reproducible random streams: one 64-bit seed per experiment, and run i draws from its own
// engine derived from (seed, i), so results do not depend on the number of threads.
// The engine (std::mt19937_64) and Boost.Random's distributions have fixed, specified output
// on every standard library.
#ifndef NATGRAD_ROLLOUT_RANDOM_STREAM_H_
#define NATGRAD_ROLLOUT_RANDOM_STREAM_H_

#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace natgrad {

using RandomEngine = std::mt19937_64;

// The engine of run `run_index` of the experiment with seed `seed` (SplitMix64 mixing of both,
// so neighbouring seeds and runs give unrelated streams).
RandomEngine RandomStream(std::uint64_t seed, std::uint64_t run_index);

// A vector of independent N(0, 1) draws (Boost.Random's normal distribution).
Eigen::VectorXd StandardNormalVector(Eigen::Index size, RandomEngine& engine);

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_RANDOM_STREAM_H_
