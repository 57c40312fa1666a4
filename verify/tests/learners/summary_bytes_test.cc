// A LearnerSummary through its bytes and back: every bit of every number and of the message
// survives (the distributed experiments' CSV and JSON depend on it), and bytes that are not a
// summary are refused rather than read past.
#include "natgrad/learners/summary_bytes.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace natgrad {
namespace summary_bytes_test {

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Values a copy through text, or a careless comparison, would get wrong.
LearnerSummary Awkward() {
  LearnerSummary s;
  s.termination = LearnerTermination::kUnstable;
  s.resets = 1LL << 40;
  s.message = std::string("nac: 3 updates\0 and a NUL", 25);
  const double nan_with_payload = std::bit_cast<double>(0x7ff8000000000123ULL);
  Eigen::VectorXd theta(5);
  theta << -0.0, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0, -1e308, nan_with_payload;
  s.trace.push_back({0, 0, 0.0, theta, 53.404583507576651});
  s.trace.push_back({1, 30, 0.5, Eigen::VectorXd(), std::nullopt});
  s.trace.push_back({2, 60, 1.0, theta.reverse(), std::numeric_limits<double>::infinity()});
  return s;
}

TEST(SummaryBytes, RoundTripKeepsEveryBit) {
  const LearnerSummary s = Awkward();
  const LearnerSummary back = SummaryFromBytes(SummaryBytes(s));
  EXPECT_EQ(back.termination, s.termination);
  EXPECT_EQ(back.resets, s.resets);
  EXPECT_EQ(back.message, s.message);
  ASSERT_EQ(back.trace.size(), s.trace.size());
  for (std::size_t k = 0; k < s.trace.size(); ++k) {
    const TracePoint &a = s.trace[k], &b = back.trace[k];
    EXPECT_EQ(b.update, a.update);
    EXPECT_EQ(b.samples, a.samples);
    EXPECT_TRUE(SameBits(b.seconds, a.seconds));
    ASSERT_EQ(b.theta.size(), a.theta.size()) << "point " << k;
    for (Eigen::Index j = 0; j < a.theta.size(); ++j) {
      EXPECT_TRUE(SameBits(b.theta(j), a.theta(j))) << "point " << k << ", theta " << j;
    }
    ASSERT_EQ(b.J.has_value(), a.J.has_value()) << "point " << k;
    if (a.J) {
      EXPECT_TRUE(SameBits(*b.J, *a.J)) << "point " << k;
    }
  }
  EXPECT_EQ(SummaryBytes(back), SummaryBytes(s));
  const LearnerSummary empty = SummaryFromBytes(SummaryBytes(LearnerSummary{}));
  EXPECT_TRUE(empty.trace.empty());
  EXPECT_TRUE(empty.completed());
}

TEST(SummaryBytes, RefusesWhatIsNoSummary) {
  const std::string bytes = SummaryBytes(Awkward());
  // Every strict prefix is too short, and one byte more is left over.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    EXPECT_THROW((void)SummaryFromBytes(std::string_view(bytes).substr(0, n)),
                 std::invalid_argument)
        << n << " of " << bytes.size() << " bytes";
  }
  try {
    (void)SummaryFromBytes(bytes + 'x');
    ADD_FAILURE() << "a byte left over was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "summary bytes: 1 left over after the summary");
  }
  std::string unknown = bytes;
  unknown[0] = 7;  // the termination's first byte
  EXPECT_THROW((void)SummaryFromBytes(unknown), std::invalid_argument);
  // A message length beyond the bytes: refused before anything is allocated for it.
  std::string huge = bytes;
  const long long length = std::numeric_limits<long long>::max();
  std::memcpy(huge.data() + sizeof(int) + sizeof(long long), &length, sizeof length);
  EXPECT_THROW((void)SummaryFromBytes(huge), std::invalid_argument);
}

}  // namespace summary_bytes_test
}  // namespace natgrad
