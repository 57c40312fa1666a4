// Verdicts with power: is the mean of an estimator's batch estimates the target, to within a
// stated tolerance δ? The answer is one of
//
//   fail          the data reject "bias = 0" at the false-failure rate α;
//   pass          a (1 − β) confidence region of the bias lies inside the tolerance region
//                 {‖b‖ ≤ δ·‖target‖} (or {|b_k| ≤ δ_k}): an estimator whose bias is beyond δ
//                 passes with probability at most β, whatever the sample;
//   inconclusive  neither: the sample could not tell. A pass is never reported from a region
//                 wider than δ (that is what makes "inconclusive" the honest answer).
//
// Each batch size M is tested on its own (a same-sample baseline is biased by O(1/M): the
// default tests M = 2, where such a bias is largest, and M = 20); α is split evenly across
// the sizes, β needs no split (a pass needs every size to pass). For each size a pilot of
// fresh batches finds the entries fixed by others (checked as relations) and the covariance S
// of one batch estimate; then fresh batches (never the pilot's) are tested, in one of two
// designs (docs/verification.md derives both):
//
//   Stopping::kSequential (the default)  anytime-valid confidence sequences for the mean
//       (confidence_sequence.h), looked at after every 25 % more batches: "fail" as soon as
//       the target leaves the α sequence, "pass" as soon as the β sequence fits inside δ,
//       "inconclusive" when the budget ends first. α and β hold however early it stops, so a
//       gross bias fails after a few hundred batches and a pass costs no plan's safety margin.
//   Stopping::kFixedSize  the plan: the number n of batches at which the T² ellipsoid's
//       radius √(c_β·λ_max(S)/n) plus the typical sampling error leaves room inside δ and
//       Hotelling's T² detects a bias of δ with probability 1 − β; n batches are drawn and
//       tested once. Its regions are narrower at the planned n (no sequence's width), but it
//       always draws the whole plan.
//
// If a size needs more than the budget, the budget's batches are tested and the report says
// how many would have been needed.
#ifndef NATGRAD_VERIFY_VERDICT_H_
#define NATGRAD_VERIFY_VERDICT_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "natgrad/math/work_sharing.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad::verify {

enum class Verdict { kPass, kFail, kInconclusive };
enum class Stopping { kSequential, kFixedSize };
[[nodiscard]] const char* VerdictName(Verdict verdict);  // "pass", "fail", "inconclusive"

inline constexpr double kSmallestErrorRate = 1e-15;
// 10¹² episodes: 11.6 days at a microsecond an episode, natgrad's fastest sampler.
inline constexpr long long kMostEpisodes = 1'000'000'000'000;
inline constexpr long long kMostHeldEntries = 1LL << 27;

// Where a running verdict is, after each look of the sequential design and after each batch
// size's test in the fixed-size design (VerdictOptions::progress).
struct VerdictProgress {
  int episodes_per_batch = 0;
  long long batches = 0;    // tested at this size so far
  long long episodes = 0;   // drawn in all, pilots included
  double p_value = 1.0;     // SizeVerdict::p_value so far
  double bias_bound = 0.0;  // SizeVerdict::bias_bound at this look
  double seconds = 0.0;     // since the verdict started
};

struct VerdictOptions {
  // δ: the bias that must be detected, relative to ‖target‖; or, if `absolute_tolerance` has
  // one entry per component, |bias_k| ≤ absolute_tolerance_k.
  double relative_tolerance = 0.05;
  Eigen::VectorXd absolute_tolerance;
  // α and β lie in [kSmallestErrorRate, 1): below 1e-15 the quantiles behind the plan are at
  // the end of double precision (1 − β rounds to 1) and no budget could meet the plan.
  double false_failure_rate = 1e-4;  // α: P(fail) for an unbiased estimator
  double false_pass_rate = 0.05;     // β: P(pass) for a bias beyond δ
  // Episodes per batch, each size tested on its own; empty: the check's own default, {2, 20}
  // for a mean (VerifyMean), {ConsistencyBatchSize(d)} for a limit (VerifyLimit).
  std::vector<int> batch_sizes;
  int pilot_batches = 200;  // per batch size (at least dimension + 2 are used)
  // The budget, over all sizes, pilots included: in [1, kMostEpisodes]. A size's tested batches
  // are held in memory, at most kMostHeldEntries estimate entries (1 GiB); a plan past that is
  // cut to it like one past the budget (the report says so).
  long long max_episodes = 4'000'000;
  std::uint64_t seed = 1;  // replay: the same seed gives the same verdict, bit for bit
  Stopping stopping = Stopping::kSequential;  // the design: see the top of this file
  // Test ĝ − B(h − E h) for the statistics h of the same episodes whose means the check knows
  // exactly (VerifyUnbiased and VerifyExpectation: natgrad's own unbiased GPOMDP and the score
  // sums; see ControlVariates below), the default: the same α and β, a smaller variance, and
  // in a property more decisive cases; false: ĝ itself (docs/verification.md).
  bool control_variates = true;
  // A wall-clock budget in seconds beside max_episodes (0: none), looked at after each look of
  // the sequential design and before each batch size: once spent, the verdict stops,
  // inconclusive at the sizes not yet decided (SizeVerdict::out_of_time; the reason says so).
  // Where it stops depends on the machine's speed: such a run replays bit for bit only to the
  // same stop. Not with work_sharing, whose ranks' clocks would disagree on where to stop.
  double max_seconds = 0.0;
  // Called on the calling thread with where the run is (see VerdictProgress); empty: none.
  std::function<void(const VerdictProgress&)> progress;
  // Where the batch estimates are computed (not owned; it must outlive the check): null, this
  // process, in order; an mpi::MpiWorkSharing spreads them over an MPI job's ranks, each rank
  // calling the estimator in batch order (never on two threads at once). The verdict and every
  // number of its report are the same bits wherever the batches were computed.
  const WorkSharing* work_sharing = nullptr;

  // @throws std::invalid_argument naming the option and the rule it breaks.
  void Validate(Eigen::Index dimension) const;
};

// One batch size's test.
struct SizeVerdict {
  int episodes_per_batch = 0;
  Verdict verdict = Verdict::kInconclusive;
  long long batches = 0;  // tested (after the pilot)
  // What δ needs at this size: fixed size, the pilot's plan; sequential, the batches it took to
  // decide, or (inconclusive) what the last look's spread says a pass would need. −1: untested.
  long long planned_batches = 0;
  // Of "bias = 0", an upper bound: T²'s (fixed size), or the anytime-valid one of the α
  // sequence, the least over its looks (sequential); α for a broken relation (below). Never
  // below kLeastPValue (mean_tests.h), printed "≤ 2.2e-308" there: never 0.
  double p_value = 1.0;
  // An entry that is an exact affine function of others (or a constant) in every pilot batch
  // whose target breaks that relation by relation_gap: the size fails. An estimator with the
  // target's mean would deviate from the relation in fewer than ln(1/α)/n of its batches (n
  // pilot batches), each time by more than rare_deviation_bound = gap·n/ln(1/α); α holds for
  // every estimator whose deviations stay below that bound.
  std::string broken_relation;
  double relation_gap = 0.0;
  double rare_deviation_bound = 0.0;
  // An entry the pilot saw as such a function of others but the tested batches did not (an
  // event too rare for the pilot): the size is inconclusive, untested.
  std::string pilot_missed;
  // The condition number of the pilot's covariance of the tested entries where it exceeds the
  // 1e12 that T² inverts to accuracy (a relation that holds in all but a few batches, or a
  // direction of the estimate with almost no variance): the size is inconclusive, untested;
  // 0 otherwise.
  double untestable_condition = 0.0;
  // ‖pilot mean − target‖/‖target‖ if every entry was the same in all pilot batches (the size
  // fails as a broken relation if an entry is off its target, else is inconclusive, untested);
  // −1 otherwise.
  double constant_gap = -1.0;
  double false_failure_rate = 0;  // α of this size
  // Whether the control variates were used at this size (they are not where they would
  // explain the estimate exactly, leaving nothing to test), and the share of the estimate's
  // variance, tr Cov, they removed on the pilot batches.
  bool controlled = false;
  double variance_removed = 0.0;
  bool out_of_time = false;  // stopped undecided by VerdictOptions::max_seconds
  Eigen::VectorXd mean;      // of the batch estimates
  // (mean_k − target_k) / standard error_k; NaN for an entry fixed by the others (tested as a
  // relation, see broken_relation).
  Eigen::VectorXd z_scores;
  // The bias as a fraction of the tolerance (in norm, or the worst component): the estimate,
  // ‖mean − target‖ of the tested entries, and an interval at confidence 1 − β, the least and
  // the largest bias compatible with the data (anytime-valid in the sequential design). A pass
  // needs bias_bound ≤ 1; bias_least > 0 says the data exclude a zero bias at 1 − β.
  double bias_estimate = 0.0;
  double bias_least = 0.0;
  double bias_bound = 0.0;
  // The bias (in the least favourable direction) that this size's test detects with
  // probability 1 − β, as a fraction of the tolerance: the detectable bias at the run's size.
  // A fixed-size pass needs it ≤ 1 too, so it always comes from a sample that would have failed
  // a bias of δ with probability ≥ 1 − β; a sequential pass needs no such check (its β
  // sequence bounds the false-pass rate by itself).
  double detectable_bias = 0.0;
};

struct VerdictReport {
  Verdict verdict = Verdict::kInconclusive;
  std::string reason;               // one sentence: why this verdict
  std::string statistic;            // what was tested against the target
  std::vector<std::string> labels;  // the components' names, in order
  Eigen::VectorXd target;
  double tolerance = 0.0;  // δ·‖target‖ (relative), or 0 with absolute tolerances
  std::vector<std::string> control_variates;  // the names of those used at some size
  std::vector<SizeVerdict> sizes;  // in options.batch_sizes order; sequential: up to a fail
  long long episodes = 0;          // drawn in all, pilots included
  std::uint64_t seed = 0;
  Stopping stopping = Stopping::kSequential;

  [[nodiscard]] bool passed() const { return verdict == Verdict::kPass; }
  // The verdict, the reason, each size's batches, p-value, bias with its interval and
  // detectable bias,
  // the labelled z-scores (largest first, ties by index), and how to replay the run.
  [[nodiscard]] std::string Describe() const;
  // The same with `replay`, how to replay the verdict in the caller's language (the Python
  // bindings' "natgrad.VerdictOptions(seed=…)"), as its last line.
  [[nodiscard]] std::string Describe(const std::string& replay) const;
};

// One batch estimate: the estimator applied to `episodes` episodes drawn from the random
// streams first, first.Offset(1), … (first.seed is the options' seed).
using BatchDraw = std::function<Eigen::VectorXd(RandomSeed first, int episodes)>;

// The verdict on E[draw] = target. `labels` name the components (empty: "[0]", "[1]", …).
// @throws std::invalid_argument for invalid options, labels of the wrong count, or an estimate
//   of the wrong size or not finite (naming the batch and the first offending entry).
[[nodiscard]] VerdictReport VerifyMean(const BatchDraw& draw, const Eigen::VectorXd& target,
                                       std::vector<std::string> labels,
                                       const VerdictOptions& options);

// Statistics h of the same episodes as an estimate ĝ whose means E h are known exactly. The
// verdict then tests ĝ − B(h − E h), whose mean is E ĝ whatever B is: B = Cov(ĝ, h)Cov(h)⁺ is
// fit on the pilot batches (least squares, minimum norm where h's covariance is singular) and
// held fixed, so the tested batches stay independent draws of one statistic and α and β hold
// as without; only the variance falls, by the share of ĝ's variance that h explains.
struct ControlVariates {
  std::vector<std::string> names;  // what h holds, in order, for the report
  Eigen::VectorXd means;           // E h
};

// VerifyMean for a draw that returns [ĝ; h], h with controls.means.size() entries (used when
// options.control_variates; else h is dropped).
// @throws std::invalid_argument as VerifyMean, or if controls.means is empty or not finite.
[[nodiscard]] VerdictReport VerifyMeanWithControls(const BatchDraw& draw,
                                                   const ControlVariates& controls,
                                                   const Eigen::VectorXd& target,
                                                   std::vector<std::string> labels,
                                                   const VerdictOptions& options);

// VerifyMean's default batch sizes: M = 2, where a baseline fit on its own batch is most
// biased, and M = 20.
inline const std::vector<int>& MeanBatchSizes() {
  static const std::vector<int> sizes{2, 20};
  return sizes;
}

// VerifyLimit's default n for a limit of d entries: 10(d + 1), well above the d + 1 unknowns of
// a regression with an offset (eNAC's w and baseline), whose estimate at fewer episodes than
// unknowns is not even defined, and where its O(1/n²) remainder is small.
[[nodiscard]] constexpr int ConsistencyBatchSize(Eigen::Index d) {
  return 10 * (static_cast<int>(d) + 1);
}

// Consistency: the verdict on lim_{n→∞} E[draw(·, n)] = limit, for an estimator that is not
// unbiased but converges, with a bias b(n) = c/n + O(1/n²) (any smooth function of sample
// means: regressions such as eNAC's w and LSTD-Q's critic, ratio and self-normalised
// estimators). The error's fall towards the limit is tested at doubling sizes: the Richardson
// combination 2·ĝ(2n) − ĝ(n) of two independent estimates (3n episodes) cancels the c/n term,
// and VerifyMean's procedure is applied to it, n running over options.batch_sizes (default
// {ConsistencyBatchSize(d)}; choose the sizes at which the estimator is used: the O(1/n²)
// remainder must lie well below δ there, or a correct estimator may fail). An estimator converging
// to another limit fails once δ is resolved; one whose bias falls slower than 1/n fails where what
// remains exceeds δ.
// @throws std::invalid_argument as VerifyMean, or if the estimates at n and 2n differ in size.
[[nodiscard]] VerdictReport VerifyLimit(const BatchDraw& draw, const Eigen::VectorXd& limit,
                                        std::vector<std::string> labels,
                                        const VerdictOptions& options);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_VERDICT_H_
