// A calibration run: one verdict repeated at consecutive seeds, to measure its error rates
// rather than trust them. A correct estimator must fail at most α of the time; one biased by δ
// or more must pass at most β of the time. Each repetition is a whole verdict, a pure function
// of its seed, so the repetitions can be shared over the ranks of an MPI job
// (natgrad/mpi/mpi_work_sharing.h) and give the same counts for any rank count.
#ifndef NATGRAD_VERIFY_REPEATED_VERDICTS_H_
#define NATGRAD_VERIFY_REPEATED_VERDICTS_H_

#include <cstdint>
#include <functional>
#include <vector>

#include "natgrad/math/work_sharing.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

struct RepeatedVerdicts {
  std::uint64_t first_seed = 0;
  std::vector<Verdict> verdicts;  // verdicts[r]: the verdict at seed first_seed + r

  [[nodiscard]] int Count(Verdict verdict) const;
  // The seeds at which `verdict` came (to replay one: the verdict with that seed).
  [[nodiscard]] std::vector<std::uint64_t> Seeds(Verdict verdict) const;
  // P(Binomial(n, rate) ≥ Count(verdict)), n the repetitions: how often a verdict whose true
  // rate of `verdict` is `rate` would come at least this often. Small (say below 1e-3) for
  // kFail at α: the verdict fails a correct estimator more often than it states; for kPass at
  // β with an estimator biased by δ: it passes a biased one more often than it states.
  // @throws std::invalid_argument if rate ∉ [0, 1].
  [[nodiscard]] double UpperTail(Verdict verdict, double rate) const;
};

// verdict(seed) at seed = first_seed … first_seed + repetitions − 1: in order in this process
// (sharing null), or shared out by `sharing`, whose pieces may run on several threads at once
// (verdict must then be safe to call so; natgrad's estimators and problems are).
// @throws std::invalid_argument if repetitions < 1 or the seeds would wrap around; what verdict
//   throws, for the lowest seed that throws.
RepeatedVerdicts RepeatVerdict(const std::function<Verdict(std::uint64_t seed)>& verdict,
                               std::uint64_t first_seed, int repetitions,
                               const WorkSharing* sharing = nullptr);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_REPEATED_VERDICTS_H_
