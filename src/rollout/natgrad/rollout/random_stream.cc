#include "natgrad/rollout/random_stream.h"

#include <boost/random/normal_distribution.hpp>

namespace natgrad {
namespace {

// SplitMix64 finaliser (Steele, Lea & Flood 2014).
std::uint64_t SplitMix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

RandomEngine RandomStream(std::uint64_t seed, std::uint64_t run_index) {
  return RandomEngine(SplitMix64(SplitMix64(seed) ^ run_index));
}

Eigen::VectorXd StandardNormalVector(Eigen::Index size, RandomEngine& engine) {
  boost::random::normal_distribution<double> normal;
  Eigen::VectorXd v(size);
  for (Eigen::Index i = 0; i < size; ++i) v(i) = normal(engine);
  return v;
}

}  // namespace natgrad
