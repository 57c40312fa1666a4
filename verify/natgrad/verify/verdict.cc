#include "natgrad/verify/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/mean_tests.h"
#include "natgrad/verify/problem.h"
#include "natgrad/verify/size_test.h"

namespace natgrad::verify {

const char* VerdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::kPass: return "pass";
    case Verdict::kFail: return "fail";
    default: return "inconclusive";
  }
}

void VerdictOptions::Validate(Eigen::Index dimension) const {
  const auto fail = [](const std::string& rule) { throw std::invalid_argument(rule); };
  if (absolute_tolerance.size() == 0) {
    if (!(relative_tolerance > 0.0 && std::isfinite(relative_tolerance))) {
      fail("relative_tolerance: must be finite and > 0, got " + FormatNumber(relative_tolerance));
    }
  } else if (absolute_tolerance.size() != dimension || !(absolute_tolerance.array() > 0.0).all() ||
             !absolute_tolerance.allFinite()) {
    fail("absolute_tolerance: must have " + std::to_string(dimension) +
         " finite entries > 0 (one per component), got " + FormatMatrix(absolute_tolerance));
  }
  for (const auto& [name, rate] : {std::pair{"false_failure_rate", false_failure_rate},
                                   {"false_pass_rate", false_pass_rate}}) {
    if (!(rate >= kSmallestErrorRate && rate < 1.0)) {
      fail(std::string(name) + ": must lie in [1e-15, 1), got " + FormatNumber(rate));
    }
  }
  for (const int m : batch_sizes) {
    if (m < 1) fail("batch_sizes: every size must be >= 1, got " + std::to_string(m));
  }
  if (pilot_batches < 2) fail("pilot_batches: must be >= 2, got " + std::to_string(pilot_batches));
  if (max_episodes < 1 || max_episodes > kMostEpisodes) {
    fail("max_episodes: must lie in [1, 1e12], got " + std::to_string(max_episodes));
  }
  if (!(max_seconds >= 0.0 && std::isfinite(max_seconds))) {
    fail("max_seconds: must be finite and >= 0 (0: no wall-clock budget), got " +
         FormatNumber(max_seconds));
  }
  if (max_seconds > 0.0 && work_sharing != nullptr) {
    fail(
        "max_seconds: a wall-clock budget needs work_sharing = null (the ranks' clocks would "
        "disagree on where to stop), got " +
        FormatNumber(max_seconds));
  }
}

namespace {

// A p-value as the bound it is: "≤ 2.2e-308" where it underflowed (never "0").
std::string PValueText(double p) {
  if (p <= kLeastPValue) return "≤ 2.2e-308";
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", p);
  return text;
}

// VerifyMean's procedure on a statistic each of whose draws at size M uses `streams` · M
// episodes (the streams first … first + streams·M − 1): 1 for a batch estimate, 3 for the
// Richardson pair of VerifyLimit; at `default_sizes` unless the options name sizes.
VerdictReport Verify(const BatchDraw& draw, const Eigen::VectorXd& target,
                     std::vector<std::string> labels, const VerdictOptions& o, int streams,
                     std::string statistic, const std::vector<int>& default_sizes,
                     const ControlVariates* controls = nullptr) {
  const Eigen::Index d = target.size();
  o.Validate(d);
  const std::vector<int>& sizes = o.batch_sizes.empty() ? default_sizes : o.batch_sizes;
  if (d < 1 || !target.allFinite()) {
    throw std::invalid_argument("the target must have >= 1 finite entry, got " +
                                FormatMatrix(target));
  }
  if (labels.empty()) labels = IndexLabels("", d);
  if (static_cast<Eigen::Index>(labels.size()) != d) {
    throw std::invalid_argument("labels: need one per component (" + std::to_string(d) + "), got " +
                                std::to_string(labels.size()));
  }
  const bool relative = o.absolute_tolerance.size() == 0;
  const Plan plan{
      .relative = relative,
      .tolerance = relative ? o.relative_tolerance * target.norm() : 0.0,
      .per_component = relative ? Eigen::VectorXd::Constant(d, 1.0) : o.absolute_tolerance,
      .alpha = o.false_failure_rate / static_cast<double>(sizes.size()),
      .beta = o.false_pass_rate,
      .budget = o.max_episodes / static_cast<long long>(sizes.size()),
      .pilot = std::max<long long>(o.pilot_batches, d + 2),
      .streams = streams,
      .round_off = 1e-9 * target.norm(),
      .controls = o.control_variates ? controls : nullptr,
      .clock = VerdictClock(o.max_seconds, o.progress)};
  if (relative && !(plan.tolerance > 0.0)) {
    throw std::invalid_argument(
        "relative_tolerance needs a target != 0; give "
        "absolute_tolerance for a zero target");
  }

  VerdictReport report;
  report.labels = labels;
  report.target = target;
  report.tolerance = plan.tolerance;
  report.seed = o.seed;
  report.statistic = std::move(statistic);
  report.stopping = o.stopping;
  const Eigen::Index control_count = controls == nullptr ? 0 : controls->means.size();
  Run run(draw, target, report.labels, o.seed, streams, control_count, o.work_sharing);
  const bool sequential = o.stopping == Stopping::kSequential;
  for (std::size_t s = 0; s < sizes.size(); ++s) {
    if (plan.clock.OutOfTime()) {  // the sizes not begun
      report.sizes.push_back({.episodes_per_batch = sizes[s],
                              .planned_batches = -1,
                              .false_failure_rate = plan.alpha,
                              .out_of_time = true});
      continue;
    }
    report.sizes.push_back((sequential ? TestSequentially : TestFixedSize)(run, s, sizes[s], target,
                                                                           report.labels, plan));
    // The sequential design stops at the first failing size: the verdict is settled.
    if (sequential && report.sizes.back().verdict == Verdict::kFail) break;
  }
  report.episodes = run.episodes();
  if (plan.controls != nullptr && std::any_of(report.sizes.begin(), report.sizes.end(),
                                              [](const SizeVerdict& v) { return v.controlled; })) {
    report.control_variates = plan.controls->names;
  }

  // Fail if any size fails; pass if all pass; otherwise inconclusive.
  char text[600];
  const auto failing =
      std::find_if(report.sizes.begin(), report.sizes.end(),
                   [](const SizeVerdict& v) { return v.verdict == Verdict::kFail; });
  const auto open = std::find_if(report.sizes.begin(), report.sizes.end(),
                                 [](const SizeVerdict& v) { return v.verdict != Verdict::kPass; });
  // The size the wall-clock budget stopped, if any: what the open sizes need is then unknown.
  const auto stopped = std::find_if(report.sizes.begin(), report.sizes.end(),
                                    [](const SizeVerdict& v) { return v.out_of_time; });
  const double beta = plan.beta;
  if (failing != report.sizes.end() && !failing->broken_relation.empty()) {
    report.verdict = Verdict::kFail;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch entry %s was %s in all %lld pilot batches and the "
                  "target is %.3g away from that: an estimator with the target's mean would "
                  "deviate in fewer than 1 batch in %.0f, by more than %.3g each time (alpha "
                  "%.3g holds for deviations below that bound)",
                  failing->episodes_per_batch, failing->broken_relation.c_str(),
                  failing->constant_gap >= 0.0 ? "constant" : "fixed by the others", plan.pilot,
                  failing->relation_gap, static_cast<double>(plan.pilot) / -std::log(plan.alpha),
                  failing->rare_deviation_bound, failing->false_failure_rate);
  } else if (failing != report.sizes.end()) {
    report.verdict = Verdict::kFail;
    std::snprintf(
        text, sizeof text,
        "at %d episodes per batch the mean differs from the target: %s p-value %s < "
        "%.3g over %lld batches",
        failing->episodes_per_batch, o.stopping == Stopping::kFixedSize ? "T²" : "anytime-valid",
        PValueText(failing->p_value).c_str(), failing->false_failure_rate, failing->batches);
  } else if (open == report.sizes.end()) {
    report.verdict = Verdict::kPass;
    std::snprintf(text, sizeof text,
                  "at every batch size the bias is within the tolerance with confidence %.3g "
                  "(largest bias bound %.0f %% of the tolerance)",
                  1.0 - beta,
                  100.0 * std::max_element(report.sizes.begin(), report.sizes.end(),
                                           [](const SizeVerdict& a, const SizeVerdict& b) {
                                             return a.bias_bound < b.bias_bound;
                                           })
                              ->bias_bound);
  } else if (open->constant_gap >= 0.0) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch every entry was the same in all %lld pilot batches, "
                  "and equal to its target: no test applies (an estimate that varies only after "
                  "an event too rare to be drawn looks the same)",
                  open->episodes_per_batch, plan.pilot);
  } else if (!open->pilot_missed.empty()) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch entry %s was fixed by the others in all %lld pilot "
                  "batches but not in the tested ones: the pilot did not see the estimate's "
                  "variation (raise pilot_batches)",
                  open->episodes_per_batch, open->pilot_missed.c_str(), plan.pilot);
  } else if (open->untestable_condition > 0.0) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch the pilot's covariance of the estimate has condition "
                  "number %.3g > 1e12: a relation among its entries that holds in all but a few "
                  "batches, or a direction with almost no variance, which T² cannot invert "
                  "(test a reparameterised or reduced estimate)",
                  open->episodes_per_batch, open->untestable_condition);
  } else if (stopped != report.sizes.end()) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "the wall-clock budget of %.3g s ran out at %d episodes per batch, %lld batches "
                  "tested, undecided (%lld episodes drawn in all)",
                  o.max_seconds, stopped->episodes_per_batch, stopped->batches, run.episodes());
  } else if (open->planned_batches < 0) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "the budget of %lld episodes leaves too few for a test at %d episodes per "
                  "batch (a pilot and at least %lld batches)",
                  o.max_episodes, open->episodes_per_batch, static_cast<long long>(d + 2));
  } else {
    report.verdict = Verdict::kInconclusive;
    // What every open size needs, for the budget that would decide them all.
    long long needed = 0;
    int unplanned = 0;
    for (const SizeVerdict& v : report.sizes) {
      if (v.verdict != Verdict::kInconclusive) continue;
      if (v.planned_batches < 0) {
        ++unplanned;
      } else {
        needed += v.planned_batches * v.episodes_per_batch;
      }
    }
    char total[160];
    std::snprintf(
        total, sizeof total, "; the open sizes together need about %lld episodes%s", needed,
        unplanned > 0
            ? (" and what " + std::to_string(unplanned) + " sizes past the budget's reach need")
                  .c_str()
            : "");
    std::snprintf(
        text, sizeof text,
        "at %d episodes per batch the data allow a bias up to %.0f %% of the tolerance "
        "and detect (at power 1 − β) only biases of %.0f %% of it or more (not rejected, p = "
        "%s): %lld batches (%lld "
        "episodes) would be needed, the budget allowed %lld%s",
        open->episodes_per_batch, 100.0 * open->bias_bound, 100.0 * open->detectable_bias,
        PValueText(open->p_value).c_str(), open->planned_batches,
        open->planned_batches * open->episodes_per_batch, open->batches, total);
  }
  report.reason = text;
  return report;
}

}  // namespace

VerdictReport VerifyMean(const BatchDraw& draw, const Eigen::VectorXd& target,
                         std::vector<std::string> labels, const VerdictOptions& options) {
  return Verify(draw, target, std::move(labels), options, 1, "the batch estimate",
                MeanBatchSizes());
}

VerdictReport VerifyMeanWithControls(const BatchDraw& draw, const ControlVariates& controls,
                                     const Eigen::VectorXd& target, std::vector<std::string> labels,
                                     const VerdictOptions& options) {
  if (controls.means.size() == 0 || !controls.means.allFinite()) {
    throw std::invalid_argument("control variates: need >= 1 finite mean, got " +
                                FormatMatrix(controls.means));
  }
  return Verify(draw, target, std::move(labels), options, 1, "the batch estimate", MeanBatchSizes(),
                &controls);
}

VerdictReport VerifyLimit(const BatchDraw& draw, const Eigen::VectorXd& limit,
                          std::vector<std::string> labels, const VerdictOptions& options) {
  return Verify(
      [&draw](RandomSeed first, int n) -> Eigen::VectorXd {
        const Eigen::VectorXd twice = draw(first, 2 * n);
        const Eigen::VectorXd once = draw(first.Offset(2 * static_cast<std::uint64_t>(n)), n);
        if (twice.size() != once.size()) {
          throw std::invalid_argument("the estimates from " + std::to_string(2 * n) + " and " +
                                      std::to_string(n) + " episodes have " +
                                      std::to_string(twice.size()) + " and " +
                                      std::to_string(once.size()) + " entries");
        }
        return 2.0 * twice - once;
      },
      limit, std::move(labels), options, 3,
      "the extrapolated limit 2·ĝ(2n) − ĝ(n), n the episodes per batch below (3n a draw)",
      {ConsistencyBatchSize(limit.size())});
}

std::string VerdictReport::Describe() const {
  return Describe("replay: VerdictOptions::seed = " + std::to_string(seed) + " (NATGRAD_SEED=" +
                  std::to_string(seed) + " where the seed comes from SeedFromEnvironment)");
}

std::string VerdictReport::Describe(const std::string& replay) const {
  std::ostringstream out;
  out.precision(4);
  out << "verdict: " << VerdictName(verdict) << " — " << reason << "\n";
  out << "tested: " << statistic;
  if (!control_variates.empty()) {
    out << " less B(h − E h), h the control variates";
    for (std::size_t i = 0; i < control_variates.size(); ++i) {
      out << (i == 0 ? ": " : "; ") << control_variates[i];
    }
    out << " (B fit on the pilot; variance removed:";
    for (const SizeVerdict& v : sizes) {
      out << " " << v.episodes_per_batch << " per batch ";
      if (v.controlled) {
        // Six digits: 99.998 % is not 100 %.
        out << FormatNumber(100.0 * v.variance_removed) << " %";
      } else {
        out << "not used";
      }
    }
    out << ")";
  }
  out << "\n";
  out << "target norm " << target.norm();
  if (tolerance > 0.0) out << ", tolerance ‖bias‖ <= " << tolerance;
  out << "; " << episodes << " episodes, seed " << seed << "\n";
  for (const SizeVerdict& v : sizes) {
    out << "  " << v.episodes_per_batch << " episodes per batch: ";
    if (v.planned_batches < 0) {
      out << (v.out_of_time ? "not tested (wall-clock budget)\n" : "not tested (budget)\n");
      continue;
    }
    if (!v.broken_relation.empty()) {
      out << "fail: " << v.broken_relation << " was "
          << (v.constant_gap >= 0.0 ? "constant" : "fixed by the others")
          << " in every pilot batch, its target " << v.relation_gap
          << " away (unless it deviates rarely by more than " << v.rare_deviation_bound << ")\n";
      continue;
    }
    if (v.constant_gap >= 0.0) {
      out << "inconclusive: every entry the same in all pilot batches, and at its target\n";
      continue;
    }
    if (!v.pilot_missed.empty()) {
      out << "inconclusive: " << v.pilot_missed
          << " was fixed by the others in the pilot batches but varies in the tested ones\n";
      continue;
    }
    if (v.untestable_condition > 0.0) {
      out << "inconclusive: the pilot's covariance has condition number "
          << FormatNumber(v.untestable_condition) << " > 1e12, beyond T²\n";
      continue;
    }
    out << VerdictName(v.verdict) << ", " << v.batches << " batches (";
    if (stopping == Stopping::kFixedSize) {
      out << v.planned_batches << " planned";
    } else if (v.verdict == Verdict::kInconclusive) {
      out << "sequential, " << (v.out_of_time ? "stopped by the wall-clock budget, " : "")
          << "about " << v.planned_batches << " needed";
    } else {
      out << "sequential, stopped once decided";
    }
    out << "), " << (stopping == Stopping::kFixedSize ? "" : "anytime ") << "p-value "
        << PValueText(v.p_value) << " (alpha " << v.false_failure_rate << "), bias "
        << 100.0 * v.bias_estimate << " % of the tolerance (" << 100.0 * v.bias_least << " to "
        << 100.0 * v.bias_bound << " % at confidence 1 − beta), detectable bias "
        << 100.0 * v.detectable_bias << " %";
    out << "\n    z (largest first):";
    std::vector<Eigen::Index> order, fixed;
    for (Eigen::Index k = 0; k < v.z_scores.size(); ++k) {
      (std::isnan(v.z_scores(k)) ? fixed : order).push_back(k);
    }
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return std::abs(v.z_scores(a)) > std::abs(v.z_scores(b));
    });
    for (const Eigen::Index k : order) {
      out << " " << labels[static_cast<std::size_t>(k)] << " " << v.z_scores(k);
    }
    if (!fixed.empty()) {
      out << "\n    fixed by the others in every batch (checked as relations):";
      for (const Eigen::Index k : fixed) out << " " << labels[static_cast<std::size_t>(k)];
    }
    out << "\n";
  }
  out << replay;
  return out.str();
}

}  // namespace natgrad::verify
