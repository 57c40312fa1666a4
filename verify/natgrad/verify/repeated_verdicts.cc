#include "natgrad/verify/repeated_verdicts.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/binomial.hpp>

#include "natgrad/math/matrix_checks.h"

namespace natgrad::verify {

int RepeatedVerdicts::Count(Verdict verdict) const {
  return static_cast<int>(std::count(verdicts.begin(), verdicts.end(), verdict));
}

std::vector<std::uint64_t> RepeatedVerdicts::Seeds(Verdict verdict) const {
  std::vector<std::uint64_t> seeds;
  for (std::size_t r = 0; r < verdicts.size(); ++r) {
    if (verdicts[r] == verdict) seeds.push_back(first_seed + r);
  }
  return seeds;
}

double RepeatedVerdicts::UpperTail(Verdict verdict, double rate) const {
  if (!(rate >= 0.0 && rate <= 1.0)) {
    throw std::invalid_argument("rate: must lie in [0, 1], got " + FormatNumber(rate));
  }
  const int k = Count(verdict);
  if (k == 0) return 1.0;
  const boost::math::binomial_distribution<double> binomial(static_cast<double>(verdicts.size()),
                                                            rate);
  return boost::math::cdf(boost::math::complement(binomial, static_cast<double>(k - 1)));
}

RepeatedVerdicts RepeatVerdict(const std::function<Verdict(std::uint64_t seed)>& verdict,
                               std::uint64_t first_seed, int repetitions,
                               const WorkSharing* sharing) {
  if (repetitions < 1) {
    throw std::invalid_argument("repetitions: must be >= 1, got " + std::to_string(repetitions));
  }
  if (first_seed >
      std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(repetitions - 1)) {
    throw std::invalid_argument("repetitions: seeds from " + std::to_string(first_seed) +
                                " on would wrap around after " + std::to_string(repetitions));
  }
  RepeatedVerdicts result{first_seed, std::vector<Verdict>(repetitions)};
  if (sharing == nullptr) {
    for (int r = 0; r < repetitions; ++r) result.verdicts[r] = verdict(first_seed + r);
    return result;
  }
  const std::vector<std::string> bytes = sharing->All(
      0, repetitions, "repetition",
      [&](long long r) { return std::string(1, static_cast<char>(verdict(first_seed + r))); },
      WorkSharing::Threads::kThreads);
  for (int r = 0; r < repetitions; ++r) {
    result.verdicts[r] = static_cast<Verdict>(bytes[r].at(0));
  }
  return result;
}

}  // namespace natgrad::verify
