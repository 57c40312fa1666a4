// Reproducible random streams: one 64-bit seed per experiment, and run i draws from its own
// engine derived from (seed, i), so results do not depend on the number of threads.
// The engine (std::mt19937_64) and Boost.Random's distributions have fixed, specified output
// on every standard library.
//
// One way to pass randomness: whatever runs a loop of draws (a learner, a critic's stream, a
// batch sampler) takes a RandomSeed {seed, stream} and makes its own engines from it; a
// primitive that draws one sample (an episode, a transition, a start state) takes its caller's
// RandomEngine&.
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

// Stream `stream` of the experiment seeded `seed`.
struct RandomSeed {
  std::uint64_t seed = 1;
  std::uint64_t stream = 0;

  [[nodiscard]] RandomEngine Engine() const { return RandomStream(seed, stream); }
  // Stream stream + k: the k-th of a block of consecutive streams the caller reserved (the
  // episodes of a batch, the DOFs of a run).
  [[nodiscard]] RandomSeed Offset(std::uint64_t k) const { return {seed, stream + k}; }
  // Stream k of a family of its own, seeded by this stream's first draw: for a run that needs
  // an unbounded number of streams (one per episode of a learner) while its neighbours use
  // the next streams.
  [[nodiscard]] RandomSeed Substream(std::uint64_t k) const { return {Engine()(), k}; }
};

// A vector of independent N(0, 1) draws (Boost.Random's normal distribution).
Eigen::VectorXd StandardNormalVector(Eigen::Index size, RandomEngine& engine);

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_RANDOM_STREAM_H_
