#include "natgrad/verify/verdict.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/dependent_entries.h"
#include "natgrad/verify/mean_tests.h"
#include "natgrad/verify/problem.h"
#include "natgrad/verify/sample_size.h"

namespace natgrad::verify {
namespace {

// Streams of size index s and phase p (0 pilot, 1 test) start at ((2s + p) << 40): disjoint
// for any budget below 2⁴⁰ episodes per phase.
std::uint64_t FirstStream(std::size_t size_index, int phase, long long batch, int episodes) {
  return ((2 * static_cast<std::uint64_t>(size_index) + phase) << 40) +
         static_cast<std::uint64_t>(batch) * static_cast<std::uint64_t>(episodes);
}

// The plan: the sampling error ‖x̄ − μ‖ of an unbiased estimator is at most √(q·λ_max/n)
// with probability 0.999, q the 0.999 quantile of χ²(d) (n·‖x̄ − μ‖² is Σλ_i·χ²(1) ≤ λ_max·χ²(d));
// the pilot's variance along its leading direction is replaced by an upper confidence bound
// (kVarianceBoundZ standard errors, the standard error from the pilot's own fourth moment:
// batch estimates of score-function estimators are heavy-tailed, and a 64-batch pilot
// underestimated λ_max by up to 1.9× at 3 seeds in 20). So a correct estimator passes unless
// its pilot was unlucky, and the planned n detects a bias of δ at power 1 − β as well.
constexpr double kPlanningCoverage = 0.999;
constexpr double kVarianceBoundZ = 3.0;
constexpr double kDetectionSlack = 1.3;

// An upper confidence bound on the variance of y (centred samples): s² + z·SE(s²), with
// SE(s²)² = (m₄ − s⁴)/n from the sample's fourth moment m₄.
double UpperVariance(const Eigen::VectorXd& y) {
  const double n = static_cast<double>(y.size());
  const double s2 = y.squaredNorm() / (n - 1.0);
  const double m4 = y.array().pow(4).sum() / n;
  return s2 + kVarianceBoundZ * std::sqrt(std::max(m4 - s2 * s2, 0.0) / n);
}

double ChiSquareQuantile(double dimension, double probability) {
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(dimension),
                               probability);
}

// c_β(n): the (1 − β) quantile of T² with n samples in d dimensions.
double HotellingQuantile(double n, double d, double beta) {
  const boost::math::fisher_f_distribution<double> f(d, n - d);
  return d * (n - 1.0) / (n - d) * boost::math::quantile(f, 1.0 - beta);
}

// The noncentrality that T² at rate α detects with probability `power`, by bisection.
double DetectableNoncentrality(Eigen::Index n, Eigen::Index d, double alpha, double power) {
  double low = 0.0, high = 1.0;
  while (HotellingPower(n, d, high, alpha) < power) high *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (HotellingPower(n, d, mid, alpha) < power ? low : high) = mid;
  }
  return high;
}

struct Sample {
  Eigen::MatrixXd estimates;  // one batch estimate a row
  Eigen::VectorXd mean;
  Eigen::MatrixXd centred;     // the estimates minus their mean
  Eigen::MatrixXd covariance;  // of one batch estimate
};

// The rows × columns matrix whose row b is estimate(b): in this process in batch order, or shared
// out by `sharing` in rounds of at most kRowsPerRound rows (a fault is noticed within a round, and
// a round's exchange stays below 2²⁷ numbers), each row's doubles as its bytes.
constexpr long long kRowsPerRound = 4096;
Eigen::MatrixXd Rows(const WorkSharing* sharing, long long rows, Eigen::Index columns,
                     const std::function<Eigen::VectorXd(long long)>& estimate) {
  Eigen::MatrixXd sample(rows, columns);
  if (sharing == nullptr) {
    for (long long b = 0; b < rows; ++b) sample.row(b) = estimate(b).transpose();
    return sample;
  }
  const long long round = std::min(
      kRowsPerRound, std::max<long long>(1, (1LL << 27) / std::max<Eigen::Index>(columns, 1)));
  const auto bytes_per_row = static_cast<std::size_t>(columns) * sizeof(double);
  Eigen::VectorXd row(columns);
  for (long long start = 0; start < rows; start += round) {
    const std::vector<std::string> bytes = sharing->All(
        start, std::min(round, rows - start), "batch",
        [&](long long b) {
          const Eigen::VectorXd estimated = estimate(b);
          if (estimated.size() != columns) {
            throw std::logic_error("the row has " + std::to_string(estimated.size()) +
                                   " entries, not " + std::to_string(columns));
          }
          return std::string(reinterpret_cast<const char*>(estimated.data()), bytes_per_row);
        },
        WorkSharing::Threads::kInOrder);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      std::memcpy(row.data(), bytes[i].data(), bytes_per_row);
      sample.row(start + static_cast<long long>(i)) = row.transpose();
    }
  }
  return sample;
}

class Run {
 public:
  Run(const BatchDraw& draw, const Eigen::VectorXd& target, const std::vector<std::string>& labels,
      std::uint64_t seed, int streams, const WorkSharing* sharing)
      : draw_(draw),
        target_(target),
        labels_(labels),
        seed_(seed),
        streams_(streams),
        sharing_(sharing) {}

  Sample Draw(std::size_t size_index, int phase, long long batches, int episodes) {
    Eigen::MatrixXd estimates =
        Rows(sharing_, batches, target_.size(), [&](long long b) -> Eigen::VectorXd {
          Eigen::VectorXd g =
              draw_({seed_, FirstStream(size_index, phase, b, streams_ * episodes)}, episodes);
          RequireEstimate(
              g, target_.size(),
              "batch " + std::to_string(b) + " of " + std::to_string(episodes) + " episodes",
              labels_);
          return g;
        });
    episodes_ += batches * episodes * streams_;
    Sample s;
    s.mean = estimates.colwise().mean().transpose();
    s.centred = estimates.rowwise() - s.mean.transpose();
    s.covariance = s.centred.transpose() * s.centred / static_cast<double>(batches - 1);
    s.estimates = std::move(estimates);
    return s;
  }

  long long episodes() const { return episodes_; }

 private:
  const BatchDraw& draw_;
  const Eigen::VectorXd& target_;
  const std::vector<std::string>& labels_;
  const std::uint64_t seed_;
  const int streams_;
  const WorkSharing* sharing_;
  long long episodes_ = 0;
};

struct Eigenpair {
  double value;
  Eigen::VectorXd vector;
};

// The largest eigenvalue of a covariance and its direction; @throws if the covariance is
// singular (a component without variance cannot be tested by T²), naming the component.
Eigenpair LeadingEigenpair(const Eigen::MatrixXd& S, const std::vector<std::string>& labels) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const Eigen::Index d = S.rows();
  const double largest = eig.eigenvalues()(d - 1);  // ascending
  if (!(eig.eigenvalues()(0) > 1e-12 * largest)) {
    Eigen::Index k = 0;
    S.diagonal().minCoeff(&k);
    throw std::invalid_argument(
        "the batch estimates' covariance is singular (smallest variance in " +
        labels[static_cast<std::size_t>(k)] + " = " + FormatNumber(S(k, k)) +
        "): an entry without variance, or one fixed by the others, cannot be tested by T²");
  }
  return {largest, eig.eigenvectors().col(d - 1)};
}

}  // namespace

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
  if (batch_sizes.empty()) fail("batch_sizes: must name at least one batch size");
  for (const int m : batch_sizes) {
    if (m < 1) fail("batch_sizes: every size must be >= 1, got " + std::to_string(m));
  }
  if (pilot_batches < 2) fail("pilot_batches: must be >= 2, got " + std::to_string(pilot_batches));
  if (max_episodes < 1 || max_episodes > kMostEpisodes) {
    fail("max_episodes: must lie in [1, 1e12], got " + std::to_string(max_episodes));
  }
}

namespace {

// What the run is judged on, shared by every batch size.
struct Plan {
  bool relative;
  double tolerance;               // δ·‖target‖ (relative)
  Eigen::VectorXd per_component;  // δ_k (absolute)
  double alpha, beta;
  long long budget;  // episodes per batch size
  long long pilot;   // pilot batches
  int streams;
};

// The planning factor max(c_plan, 1.3·λ*) for r tested entries (see kDetectionSlack).
double NeededNoncentrality(const Plan& plan, Eigen::Index r) {
  const double rr = static_cast<double>(r);
  const double plan_factor =
      std::pow(std::sqrt(ChiSquareQuantile(rr, 1.0 - plan.beta)) +
                   std::sqrt(ChiSquareQuantile(
                       plan.relative ? rr : 1.0,
                       plan.relative ? kPlanningCoverage : 1.0 - (1.0 - kPlanningCoverage) / rr)),
               2);
  // The test's own λ_max, the largest of r noisy eigenvalues, runs above the pilot's bound
  // now and then: the detection requirement is planned with 30 % to spare.
  return std::max(plan_factor, kDetectionSlack * DetectableNoncentrality(
                                                     10 * (r + 2), r, plan.alpha, 1.0 - plan.beta));
}

// The norm ‖L‖₂ of the map from the tested entries' bias to the whole bias: dependent entry j
// moves by coefficients.row(j) times the tested ones. A bias of the tested entries within
// tolerance/‖L‖ keeps the whole bias within the tolerance, and a whole bias of the tolerance
// shows as at least tolerance/‖L‖ on the tested entries.
double EmbeddingNorm(const EntryDependence& dependence) {
  const auto r = static_cast<Eigen::Index>(dependence.independent.size());
  Eigen::MatrixXd L(r + dependence.coefficients.rows(), r);
  L << Eigen::MatrixXd::Identity(r, r), dependence.coefficients;
  return Eigen::JacobiSVD<Eigen::MatrixXd>(L).singularValues()(0);
}

// (mean − target)/standard error of the tested entries; NaN for the dependent ones, whose
// standard error is zero or implied by the others (their relations are checked instead).
Eigen::VectorXd ZScores(const Sample& t, const Eigen::VectorXd& target,
                        const std::vector<Eigen::Index>& tested) {
  const double n = static_cast<double>(t.estimates.rows());
  Eigen::VectorXd z = Eigen::VectorXd::Constant(target.size(), std::nan(""));
  for (const Eigen::Index k : tested) {
    z(k) = (t.mean(k) - target(k)) / std::sqrt(t.covariance(k, k) / n);
  }
  return z;
}

// One batch size: pilot, plan, test. Entries that the pilot shows to be exact affine functions
// of others are checked as relations (the target must obey them, or the size fails); the rest
// is tested by T².
SizeVerdict TestSize(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
                     const std::vector<std::string>& labels, const Plan& plan) {
  SizeVerdict v;
  v.episodes_per_batch = M;
  v.false_failure_rate = plan.alpha;
  const Eigen::Index d = target.size();
  const long long available = std::min(
      plan.budget / (static_cast<long long>(plan.streams) * M) - plan.pilot, kMostHeldEntries / d);
  if (available < d + 2) {
    v.planned_batches = -1;  // the budget does not even allow a test at this size
    return v;
  }
  const Sample p = run.Draw(size_index, 0, plan.pilot, M);
  const EntryDependence dependence = FindEntryDependence(p.estimates);
  const std::vector<Eigen::Index>& tested = dependence.independent;
  const auto r = static_cast<Eigen::Index>(tested.size());
  if (!dependence.dependent.empty() && !plan.relative) {
    throw std::invalid_argument(
        "entry " + labels[static_cast<std::size_t>(dependence.dependent.front())] +
        " is an exact function of the others: give relative_tolerance, not absolute_tolerance, "
        "for an estimate with dependent entries");
  }
  if (r == 0) {  // nothing varies: no test applies, and no pass is earned (see below)
    v.constant_gap = (p.mean - target).norm() / target.norm();
    return v;
  }
  std::vector<std::string> tested_labels;
  for (const Eigen::Index k : tested) tested_labels.push_back(labels[static_cast<std::size_t>(k)]);
  const double tolerance = plan.tolerance / EmbeddingNorm(dependence);
  const Eigen::VectorXd per_component = SelectEntries(plan.per_component, tested);

  // Batches at which the bias bound fits the tolerance and T² detects δ (norm: via λ_max;
  // per component: the worst S_kk/δ_k²).
  const Eigen::MatrixXd pilot_centred = SelectColumns(p.centred, tested);
  double spread = 0.0;  // the variance bound over the squared tolerance, worst direction
  if (plan.relative) {
    const Eigenpair leading = LeadingEigenpair(p.covariance(tested, tested), tested_labels);
    spread = UpperVariance(pilot_centred * leading.vector) / (tolerance * tolerance);
  } else {
    for (Eigen::Index k = 0; k < r; ++k) {
      spread = std::max(
          spread, UpperVariance(pilot_centred.col(k)) / (per_component(k) * per_component(k)));
    }
  }
  // In double until it is known to fit: a plan past any budget must not wrap round.
  const double needed = std::ceil(NeededNoncentrality(plan, r) * spread);
  v.planned_batches = needed > static_cast<double>(kMostEpisodes)
                          ? kMostEpisodes
                          : std::max<long long>(d + 2, static_cast<long long>(needed));
  v.batches = std::min(v.planned_batches, available);

  const Sample t = run.Draw(size_index, 1, v.batches, M);
  // A relation of the pilot that the tested batches break was the pilot's accident (an event
  // too rare for its batches): its plan and the entries it tested are not to be trusted.
  const Eigen::Index broken_in_sample = dependence.FirstBrokenRelation(t.mean);
  if (broken_in_sample >= 0) {
    v.pilot_missed = labels[static_cast<std::size_t>(broken_in_sample)];
    return v;  // inconclusive
  }
  const double n = static_cast<double>(v.batches);
  const Eigen::MatrixXd S = t.covariance(tested, tested);
  const double lambda_max = LeadingEigenpair(S, tested_labels).value;
  const Eigen::VectorXd error = SelectEntries(t.mean - target, tested);
  v.mean = t.mean;
  v.z_scores = ZScores(t, target, tested);
  v.p_value =
      HotellingT2Test(SelectColumns(t.estimates, tested), SelectEntries(target, tested), plan.alpha)
          .p_value;
  const Eigen::Index broken = dependence.FirstBrokenRelation(target);
  if (broken >= 0) v.broken_relation = labels[static_cast<std::size_t>(broken)];
  const double c_beta = HotellingQuantile(n, static_cast<double>(r), plan.beta);
  v.bias_bound = plan.relative
                     ? (error.norm() + std::sqrt(c_beta * lambda_max / n)) / tolerance
                     : ((error.array().abs() + (c_beta * S.diagonal().array() / n).sqrt()) /
                        per_component.array())
                           .maxCoeff();
  // T²'s noncentrality for a bias b is n·bᵀS⁻¹b ≥ n‖b‖²/λ_max, and ≥ n·b_k²/S_kk for a bias
  // in component k alone: the detectable bias, relative to the tolerance, from those bounds.
  const double detectable =
      DetectableNoncentrality(static_cast<Eigen::Index>(v.batches), r, plan.alpha, 1.0 - plan.beta);
  v.detectable_bias = plan.relative ? std::sqrt(detectable * lambda_max / n) / tolerance
                                    : (detectable * S.diagonal().array() / n)
                                          .sqrt()
                                          .cwiseQuotient(per_component.array())
                                          .maxCoeff();
  // A relation the target breaks cannot fail: no sample tells a biased estimate from one whose
  // entry varies only after an event too rare to have been drawn. It cannot pass either.
  v.verdict = v.p_value < plan.alpha ? Verdict::kFail
              : v.broken_relation.empty() && v.bias_bound <= 1.0 && v.detectable_bias <= 1.0
                  ? Verdict::kPass
                  : Verdict::kInconclusive;
  return v;
}

// VerifyMean's procedure on a statistic each of whose draws at size M uses `streams` · M
// episodes (the streams first … first + streams·M − 1): 1 for a batch estimate, 3 for the
// Richardson pair of VerifyLimit.
VerdictReport Verify(const BatchDraw& draw, const Eigen::VectorXd& target,
                     std::vector<std::string> labels, const VerdictOptions& o, int streams,
                     std::string statistic) {
  const Eigen::Index d = target.size();
  o.Validate(d);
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
      .alpha = o.false_failure_rate / static_cast<double>(o.batch_sizes.size()),
      .beta = o.false_pass_rate,
      .budget = o.max_episodes / static_cast<long long>(o.batch_sizes.size()),
      .pilot = std::max<long long>(o.pilot_batches, d + 2),
      .streams = streams};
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
  Run run(draw, target, report.labels, o.seed, streams, o.work_sharing);
  for (std::size_t s = 0; s < o.batch_sizes.size(); ++s) {
    report.sizes.push_back(TestSize(run, s, o.batch_sizes[s], target, report.labels, plan));
  }
  report.episodes = run.episodes();

  // Fail if any size fails; pass if all pass; otherwise inconclusive.
  char text[400];
  const auto failing =
      std::find_if(report.sizes.begin(), report.sizes.end(),
                   [](const SizeVerdict& v) { return v.verdict == Verdict::kFail; });
  const auto open = std::find_if(report.sizes.begin(), report.sizes.end(),
                                 [](const SizeVerdict& v) { return v.verdict != Verdict::kPass; });
  const double beta = plan.beta;
  if (failing != report.sizes.end()) {
    report.verdict = Verdict::kFail;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch the mean differs from the target: T² p-value %.3g < "
                  "%.3g over %lld batches",
                  failing->episodes_per_batch, failing->p_value, failing->false_failure_rate,
                  failing->batches);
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
  } else if (!open->broken_relation.empty()) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch entry %s was an exact function of the others in all "
                  "%lld pilot and tested batches, and the target breaks that relation: the "
                  "estimate is biased, or that entry varies only after an event rarer than about "
                  "3 in %lld batches (a larger budget can tell)",
                  open->episodes_per_batch, open->broken_relation.c_str(),
                  plan.pilot + open->batches, plan.pilot + open->batches);
  } else if (open->constant_gap >= 0.0) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch every entry was the same in all %lld pilot batches, "
                  "%.3g of the target's norm away from it: no test applies (an estimate that "
                  "varies only after an event too rare to be drawn looks the same)",
                  open->episodes_per_batch, plan.pilot, open->constant_gap);
  } else if (!open->pilot_missed.empty()) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "at %d episodes per batch entry %s was fixed by the others in all %lld pilot "
                  "batches but not in the tested ones: the pilot did not see the estimate's "
                  "variation (raise pilot_batches)",
                  open->episodes_per_batch, open->pilot_missed.c_str(), plan.pilot);
  } else if (open->planned_batches < 0) {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(text, sizeof text,
                  "the budget of %lld episodes leaves too few for a test at %d episodes per "
                  "batch (a pilot and at least %lld batches)",
                  o.max_episodes, open->episodes_per_batch, static_cast<long long>(d + 2));
  } else {
    report.verdict = Verdict::kInconclusive;
    std::snprintf(
        text, sizeof text,
        "at %d episodes per batch the data allow a bias up to %.0f %% of the tolerance "
        "and detect (at power 1 − β) only biases of %.0f %% of it or more (not rejected, p = "
        "%.3g): %lld batches (%lld "
        "episodes) would be needed, the budget allowed %lld",
        open->episodes_per_batch, 100.0 * open->bias_bound, 100.0 * open->detectable_bias,
        open->p_value, open->planned_batches, open->planned_batches * open->episodes_per_batch,
        open->batches);
  }
  report.reason = text;
  return report;
}

}  // namespace

VerdictReport VerifyMean(const BatchDraw& draw, const Eigen::VectorXd& target,
                         std::vector<std::string> labels, const VerdictOptions& options) {
  return Verify(draw, target, std::move(labels), options, 1, "the batch estimate");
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
      limit, std::move(labels), options, 3, "the extrapolated limit 2·ĝ(2n) − ĝ(n)");
}

std::string VerdictReport::Describe() const {
  std::ostringstream out;
  out.precision(4);
  out << "verdict: " << VerdictName(verdict) << " — " << reason << "\n";
  out << "tested: " << statistic << "\n";
  out << "target norm " << target.norm();
  if (tolerance > 0.0) out << ", tolerance ‖bias‖ <= " << tolerance;
  out << "; " << episodes << " episodes, seed " << seed << "\n";
  for (const SizeVerdict& v : sizes) {
    out << "  " << v.episodes_per_batch << " episodes per batch: ";
    if (v.planned_batches < 0) {
      out << "not tested (budget)\n";
      continue;
    }
    if (v.constant_gap >= 0.0) {
      out << "inconclusive: every entry the same in all pilot batches, " << 100.0 * v.constant_gap
          << " % of the target's norm away from it\n";
      continue;
    }
    if (!v.pilot_missed.empty()) {
      out << "inconclusive: " << v.pilot_missed
          << " was fixed by the others in the pilot batches but varies in the tested ones\n";
      continue;
    }
    out << VerdictName(v.verdict) << ", " << v.batches << " batches (" << v.planned_batches
        << " planned), p-value " << v.p_value << " (alpha " << v.false_failure_rate
        << "), bias bound " << 100.0 * v.bias_bound << " % and detectable bias "
        << 100.0 * v.detectable_bias << " % of the tolerance";
    if (!v.broken_relation.empty()) {
      out << "\n    " << v.broken_relation
          << " is fixed by the other entries in every batch; the target breaks that relation"
             " (inconclusive: biased, or varying only after a rare event)";
    }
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
  out << "replay: VerdictOptions::seed = " << seed << " (NATGRAD_SEED=" << seed
      << " where the seed comes from SeedFromEnvironment)";
  return out.str();
}

}  // namespace natgrad::verify
