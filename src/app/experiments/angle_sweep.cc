#include "app/experiments/angle_sweep.h"

#include <stdexcept>
#include <utility>

#include "app/experiments/parallel_for.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/quantiles.h"

namespace natgrad::app {

std::optional<int> AngleSweep::FirstSizeWithin(std::size_t k, double degrees) const {
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (median_degrees[i][k] <= degrees) return sizes[i];
  }
  return std::nullopt;
}

AngleSweep SweepAngles(std::vector<std::string> estimators, const RepetitionAngles& angles,
                       std::vector<int> sizes, int repetitions, std::uint64_t seed) {
  if (estimators.empty() || sizes.empty() || repetitions < 1) {
    throw std::invalid_argument("an angle sweep needs >= 1 estimator, size and repetition, got " +
                                std::to_string(estimators.size()) + ", " +
                                std::to_string(sizes.size()) + " and " +
                                std::to_string(repetitions));
  }
  for (int size : sizes) {
    if (size < 1) {
      throw std::invalid_argument("angle sweep sizes must be >= 1, got " + std::to_string(size));
    }
  }
  const std::size_t count = estimators.size();
  AngleSweep sweep{std::move(estimators), std::move(sizes), repetitions, {}};
  sweep.median_degrees.assign(sweep.sizes.size(), std::vector<double>(count, 0.0));
  ParallelFor(static_cast<int>(sweep.sizes.size()), [&](int i) {
    std::vector<std::vector<double>> degrees(count);
    for (int r = 0; r < repetitions; ++r) {
      const RandomSeed stream{seed, static_cast<std::uint64_t>(i) * repetitions + r};
      const std::vector<double> a = angles(sweep.sizes[i], stream);
      if (a.size() != count) {
        throw std::invalid_argument("a repetition gave " + std::to_string(a.size()) +
                                    " angles for " + std::to_string(count) + " estimators");
      }
      for (std::size_t k = 0; k < count; ++k) degrees[k].push_back(Degrees(a[k]));
    }
    for (std::size_t k = 0; k < count; ++k) {
      sweep.median_degrees[i][k] = Quartiles(degrees[k])[1];
    }
  });
  return sweep;
}

}  // namespace natgrad::app
