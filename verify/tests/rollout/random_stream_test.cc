#include "natgrad/rollout/random_stream.h"

#include <gtest/gtest.h>

namespace natgrad {
namespace random_stream_test {

TEST(RandomStream, SameSeedAndRunGiveTheSameStream) {
  RandomEngine a = RandomStream(7, 3), b = RandomStream(7, 3);
  EXPECT_EQ(StandardNormalVector(100, a), StandardNormalVector(100, b));
}

TEST(RandomStream, RunsAndSeedsGiveDifferentStreams) {
  RandomEngine base = RandomStream(7, 3), other_run = RandomStream(7, 4),
               other_seed = RandomStream(8, 3);
  const double first = StandardNormalVector(1, base)(0);
  EXPECT_NE(first, StandardNormalVector(1, other_run)(0));
  EXPECT_NE(first, StandardNormalVector(1, other_seed)(0));
}

TEST(RandomStream, OutputIsFixedAcrossPlatforms) {
  // Golden values: std::mt19937_64 and Boost.Random's ziggurat normal are specified
  // bit for bit, so these hold on every conforming toolchain (recorded with g++ 12, Boost 1.74).
  RandomEngine engine = RandomStream(42, 0);
  const Eigen::VectorXd v = StandardNormalVector(3, engine);
  EXPECT_EQ(v(0), -0.96076290110642359);
  EXPECT_EQ(v(1), -1.4756338951474057);
  EXPECT_EQ(v(2), 0.63579822630893967);
}

}  // namespace random_stream_test
}  // namespace natgrad
