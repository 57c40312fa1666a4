// The one "angle against sample size" loop of the paper's sample-efficiency measurements
// (estimator quality on the cart-pole and the reaching task, footnote 2 on the three-state
// chain): at each size, repetitions of a fresh draw, each giving the angle between every
// estimator's estimate and its exact target, and the median over repetitions.
#ifndef NATGRAD_APP_EXPERIMENTS_ANGLE_SWEEP_H_
#define NATGRAD_APP_EXPERIMENTS_ANGLE_SWEEP_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "natgrad/rollout/random_stream.h"

namespace natgrad::app {

// One repetition at one size: the angle (radians) of each estimator's estimate, all from one
// draw of `size` samples made from `seed`'s stream.
using RepetitionAngles = std::function<std::vector<double>(int size, RandomSeed seed)>;

struct AngleSweep {
  std::vector<std::string> estimators;
  std::vector<int> sizes;
  int repetitions = 0;
  // [size index][estimator]: the median over the repetitions of the angle in degrees.
  std::vector<std::vector<double>> median_degrees;

  // The smallest size whose median angle of estimator k is ≤ `degrees`, if any.
  [[nodiscard]] std::optional<int> FirstSizeWithin(std::size_t k, double degrees) const;
};

// Repetition r of size index i draws from RandomSeed {seed, i·R + r} (OpenMP over the sizes;
// the result does not depend on the thread count).
// @throws std::invalid_argument if there is no estimator or size, a size or R is < 1, or a
//   repetition returns another number of angles than estimators.
AngleSweep SweepAngles(std::vector<std::string> estimators, const RepetitionAngles& angles,
                       std::vector<int> sizes, int repetitions, std::uint64_t seed);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_ANGLE_SWEEP_H_
