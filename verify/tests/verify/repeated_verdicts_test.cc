// The calibration run's counting: the verdicts at consecutive seeds, in order, and the
// binomial tail that says whether a count is too many for a stated rate (against a direct sum
// of the binomial probabilities).
#include "natgrad/verify/repeated_verdicts.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace natgrad::verify {
namespace repeated_verdicts_test {

// P(Binomial(n, p) ≥ k) by summing the probability mass from k to n.
double DirectUpperTail(int k, int n, double p) {
  double tail = 0.0;
  for (int j = k; j <= n; ++j) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) +
                     j * std::log(p) + (n - j) * std::log1p(-p));
  }
  return tail;
}

TEST(RepeatedVerdicts, CountsTheVerdictsAtConsecutiveSeedsInOrder) {
  std::vector<std::uint64_t> asked;
  const RepeatedVerdicts r = RepeatVerdict(
      [&](std::uint64_t seed) {
        asked.push_back(seed);
        return seed % 5 == 0   ? Verdict::kFail
               : seed % 7 == 0 ? Verdict::kInconclusive
                               : Verdict::kPass;
      },
      40, 12);
  EXPECT_EQ(asked, (std::vector<std::uint64_t>{40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51}));
  EXPECT_EQ(r.first_seed, 40u);
  EXPECT_EQ(r.Count(Verdict::kFail), 3);
  EXPECT_EQ(r.Count(Verdict::kInconclusive), 2);
  EXPECT_EQ(r.Count(Verdict::kPass), 7);
  EXPECT_EQ(r.Seeds(Verdict::kFail), (std::vector<std::uint64_t>{40, 45, 50}));
  EXPECT_EQ(r.Seeds(Verdict::kInconclusive), (std::vector<std::uint64_t>{42, 49}));
}

TEST(RepeatedVerdicts, TheUpperTailIsTheBinomialsTail) {
  RepeatedVerdicts r{0, std::vector<Verdict>(300, Verdict::kPass)};
  for (const int fails : {1, 30, 47, 48, 120}) {
    for (int k = 0; k < 300; ++k) r.verdicts[k] = k < fails ? Verdict::kFail : Verdict::kPass;
    for (const double rate : {1e-4, 0.1, 0.5}) {
      const double expected = DirectUpperTail(fails, 300, rate);
      EXPECT_NEAR(r.UpperTail(Verdict::kFail, rate), expected, 1e-12 + 1e-10 * expected)
          << fails << " fails at rate " << rate;
    }
  }
  // The calibration test's bound: P(Binomial(300, 0.1) > 47) = 8.0e-4.
  for (int k = 0; k < 300; ++k) r.verdicts[k] = k < 48 ? Verdict::kFail : Verdict::kPass;
  EXPECT_NEAR(r.UpperTail(Verdict::kFail, 0.1), 8.0e-4, 0.05e-4);
  // None came: certain; some came at rate 0: impossible; rate 1: certain.
  EXPECT_EQ(r.UpperTail(Verdict::kInconclusive, 0.3), 1.0);
  EXPECT_EQ(r.UpperTail(Verdict::kFail, 0.0), 0.0);
  EXPECT_EQ(r.UpperTail(Verdict::kFail, 1.0), 1.0);
  EXPECT_THROW((void)r.UpperTail(Verdict::kFail, 1.5), std::invalid_argument);
  EXPECT_THROW((void)r.UpperTail(Verdict::kFail, std::nan("")), std::invalid_argument);
}

TEST(RepeatedVerdicts, RefusesNoRepetitionsAndSeedsThatWrap) {
  const auto pass = [](std::uint64_t) { return Verdict::kPass; };
  EXPECT_THROW((void)RepeatVerdict(pass, 1, 0), std::invalid_argument);
  const std::uint64_t last = std::numeric_limits<std::uint64_t>::max();
  EXPECT_THROW((void)RepeatVerdict(pass, last - 1, 3), std::invalid_argument);
  EXPECT_EQ(RepeatVerdict(pass, last - 2, 3).Count(Verdict::kPass), 3);
}

}  // namespace repeated_verdicts_test
}  // namespace natgrad::verify
