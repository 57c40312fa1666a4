// The experiments' one "angle against sample size" loop: which stream each repetition gets,
// that the medians are the medians of the repetitions' angles in degrees, that the thread
// count does not change them, and its refusals.
#include "app/experiments/angle_sweep.h"

#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <omp.h>

#include "app/experiments/footnote_two.h"
#include "support/refusal.h"

namespace natgrad::app {
namespace angle_sweep_test {

// Angles that encode what the repetition was given: estimator 0 gets stream/1000 rad, 1 gets
// 1/size rad.
std::vector<double> Encoding(int size, RandomSeed seed) {
  EXPECT_EQ(seed.seed, 9u);
  return {static_cast<double>(seed.stream) / 1000.0, 1.0 / size};
}

TEST(AngleSweep, RepetitionRofSizeIDrawsStreamIRPlusRAndTheMedianIsInDegrees) {
  const AngleSweep sweep = SweepAngles({"stream", "size"}, Encoding, {10, 20, 30}, 5, 9);
  ASSERT_EQ(sweep.median_degrees.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    // Streams 5i … 5i + 4: the median is 5i + 2.
    EXPECT_DOUBLE_EQ(sweep.median_degrees[i][0],
                     (5.0 * i + 2.0) / 1000.0 * 180.0 / std::numbers::pi);
    EXPECT_DOUBLE_EQ(sweep.median_degrees[i][1], 1.0 / sweep.sizes[i] * 180.0 / std::numbers::pi);
  }
  EXPECT_EQ(sweep.repetitions, 5);
  // The "size" angles are 5.73°, 2.86° and 1.91°.
  EXPECT_EQ(sweep.FirstSizeWithin(1, 3.0), 20);
  EXPECT_EQ(sweep.FirstSizeWithin(1, 1.0), std::nullopt);
  EXPECT_EQ(sweep.FirstSizeWithin(1, 6.0), 10);
}

TEST(AngleSweep, TheThreadCountDoesNotChangeAMeasuredSweep) {
  // Footnote 2's MDP at two sizes, 3 repetitions: 1 thread against the default.
  const FootnoteTwo parallel = RunFootnoteTwo({0.0, 0.95}, {100, 1000}, 3, 4);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const FootnoteTwo serial = RunFootnoteTwo({0.0, 0.95}, {100, 1000}, 3, 4);
  omp_set_num_threads(threads);
  EXPECT_EQ(parallel.sweep.median_degrees, serial.sweep.median_degrees);
  EXPECT_EQ(parallel.sweep.estimators,
            (std::vector<std::string>{"gpomdp_beta_0", "gpomdp_beta_0.95", "nac"}));
}

TEST(AngleSweep, RefusesEmptyOrBadSizesAndAWrongNumberOfAngles) {
  EXPECT_EQ(testing::RefusalOf([] { (void)SweepAngles({}, Encoding, {10}, 5, 9); }),
            "an angle sweep needs >= 1 estimator, size and repetition, got 0, 1 and 5");
  EXPECT_EQ(testing::RefusalOf([] {
              (void)SweepAngles({"a", "b"}, Encoding, {10, 0}, 5, 9);
            }),
            "angle sweep sizes must be >= 1, got 0");
  EXPECT_EQ(testing::RefusalOf([] { (void)SweepAngles({"a"}, Encoding, {10}, 5, 9); }),
            "a repetition gave 2 angles for 1 estimators");
  EXPECT_EQ(testing::RefusalOf([] { (void)RunFootnoteTwo({1.0}, {100}, 3, 4); }),
            "GPOMDP's eligibility discount beta must lie in [0, 1), got 1");
}

TEST(AngleSweep, AnErrorInsideTheParallelLoopReachesTheCallerFromTheLowestSize) {
  const RepetitionAngles failing = [](int size, RandomSeed) -> std::vector<double> {
    if (size >= 20) throw std::invalid_argument("size " + std::to_string(size));
    return {0.0};
  };
  EXPECT_EQ(testing::RefusalOf([&] {
              (void)SweepAngles({"a"}, failing, {10, 30, 20}, 2, 1);
            }),
            "size 30");
}

}  // namespace angle_sweep_test
}  // namespace natgrad::app
