#include "natgrad/verify/size_test.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/mean_tests.h"
#include "natgrad/verify/sample_size.h"

namespace natgrad::verify {
namespace {

// Streams of size index s and phase p (0 pilot, 1 test) start at ((2s + p) << 40): disjoint
// for any budget below 2⁴⁰ episodes per phase.
std::uint64_t FirstStream(std::size_t size_index, int phase, long long batch, int episodes) {
  return ((2 * static_cast<std::uint64_t>(size_index) + phase) << 40) +
         static_cast<std::uint64_t>(batch) * static_cast<std::uint64_t>(episodes);
}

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

// λ = min(1, min_j δ_j / Σ_k |c_jk| δ_k) over the dependent entries j (c their relations to
// the tested k): tested biases within λδ_k keep every dependent one within its δ_j, and a
// dependent bias of δ_j puts some tested one at λδ_k or more, so per-component tolerances of
// λδ_k on the tested entries keep both the pass and the power of the whole estimate's.
double PerComponentShrink(const EntryDependence& dependence, const Eigen::VectorXd& delta) {
  const Eigen::VectorXd tested = SelectEntries(delta, dependence.independent);
  double shrink = 1.0;
  for (std::size_t j = 0; j < dependence.dependent.size(); ++j) {
    const double reach =
        dependence.coefficients.row(static_cast<Eigen::Index>(j)).cwiseAbs().dot(tested);
    if (reach > 0.0) shrink = std::min(shrink, delta(dependence.dependent[j]) / reach);
  }
  return shrink;
}

// How much more ill-conditioned than ĝ's the adjusted statistic's covariance may be. Controls
// that all but explain one direction of ĝ leave there a variance made of the pilot's misfit of
// B, rare and heavy-tailed, which a few hundred batches underestimate: measured on a 2-state
// MDP case, natgrad's GPOMDP with its residual's condition 5.7·10⁵ against ĝ's 25 failed at
// p = 1e-35; the cart-pole's controls raise it 4.6 times, the double integrator's not at all.
constexpr double kMostConditionGrowth = 1e3;
// The largest λ_max/λ_min of a covariance that T² inverts (its relative accuracy is then about
// 1e12·2⁻⁵³ ≈ 1e-4); controls that would take it past this go unused.
constexpr double kMostTestableCondition = 1e12;

// λ_max/λ_min of a covariance; +∞ if λ_min ≤ 0 (round-off of a singular one).
double Condition(const Eigen::MatrixXd& covariance) {
  const Eigen::VectorXd lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(covariance, Eigen::EigenvaluesOnly)
          .eigenvalues();
  return lambda.minCoeff() > 0.0 ? lambda.maxCoeff() / lambda.minCoeff()
                                 : std::numeric_limits<double>::infinity();
}

// B = Cov(ĝ, h)·Cov(h)⁻¹ from the pilot's rows [ĝ; h] (least squares of the centred ĝ on the
// centred h), on the entries of h that vary independently in the pilot (FindEntryDependence):
// an entry of h fixed by others adds nothing, and one that is zero but for round-off (the
// score along a feature every action shares) would let B scale that round-off, whose mean is
// not exactly E h, up to a bias. Unless the adjusted statistic has fewer varying entries than
// ĝ: controls that explain an entry exactly (natgrad's own estimator checked against itself)
// would leave it constant, and a constant proves nothing; nor if they all but explain one
// direction (kMostConditionGrowth), or leave a covariance T² cannot invert
// (kMostTestableCondition). Then the size goes without.
void UseControls(const Eigen::MatrixXd& raw, const ControlVariates& controls, Pilot& pilot,
                 SizeVerdict& v) {
  const Eigen::Index c = controls.means.size();
  const std::vector<Eigen::Index> used = FindEntryDependence(raw.rightCols(c)).independent;
  if (used.empty()) return;
  const Eigen::MatrixXd selected = SelectColumns(raw.rightCols(c), used);
  const Eigen::MatrixXd h = selected.rowwise() - selected.colwise().mean();
  ControlAdjustment adjustment{.estimate_size = pilot.adjustment.estimate_size,
                               .B = h.colPivHouseholderQr().solve(pilot.sample.centred).transpose(),
                               .used = used,
                               .means = SelectEntries(controls.means, used)};
  Sample sample = MakeSample(adjustment.Tested(raw));
  EntryDependence dependence = FindEntryDependence(sample.estimates);
  if (dependence.independent.size() < pilot.dependence.independent.size()) return;
  const std::vector<Eigen::Index>& kept = pilot.dependence.independent;
  if (!kept.empty() &&
      Condition(sample.covariance(dependence.independent, dependence.independent)) >
          std::min(kMostConditionGrowth * Condition(pilot.sample.covariance(kept, kept)),
                   kMostTestableCondition)) {
    return;
  }
  v.controlled = true;
  v.variance_removed = 1.0 - sample.covariance.trace() / pilot.sample.covariance.trace();
  pilot.adjustment = std::move(adjustment);
  pilot.sample = std::move(sample);
  pilot.dependence = std::move(dependence);
}

}  // namespace

Run::Run(const BatchDraw& draw, const Eigen::VectorXd& target,
         const std::vector<std::string>& labels, std::uint64_t seed, int streams,
         Eigen::Index controls, const WorkSharing* sharing)
    : draw_(draw),
      target_(target),
      labels_(labels),
      seed_(seed),
      streams_(streams),
      controls_(controls),
      sharing_(sharing) {}

Eigen::MatrixXd Run::Estimates(std::size_t size_index, int phase, long long first, long long count,
                               int episodes) {
  Eigen::MatrixXd estimates =
      Rows(sharing_, count, target_.size() + controls_, [&](long long i) -> Eigen::VectorXd {
        const long long b = first + i;
        Eigen::VectorXd g =
            draw_({seed_, FirstStream(size_index, phase, b, streams_ * episodes)}, episodes);
        const std::string context =
            "batch " + std::to_string(b) + " of " + std::to_string(episodes) + " episodes";
        const Eigen::Index own = std::max<Eigen::Index>(g.size() - controls_, 0);
        RequireEstimate(g.head(own), target_.size(), context, labels_);
        RequireEstimate(g.tail(controls_), controls_, context + ", its control variates", {});
        return g;
      });
  episodes_ += count * episodes * streams_;
  return estimates;
}

Sample MakeSample(Eigen::MatrixXd rows) {
  Sample s;
  s.estimates = std::move(rows);
  s.mean = s.estimates.colwise().mean().transpose();
  s.centred = s.estimates.rowwise() - s.mean.transpose();
  s.covariance = s.centred.transpose() * s.centred / static_cast<double>(s.estimates.rows() - 1);
  return s;
}

Eigen::MatrixXd ControlAdjustment::Tested(const Eigen::MatrixXd& rows) const {
  const Eigen::MatrixXd own = rows.leftCols(estimate_size);
  if (B.size() == 0) return own;
  const Eigen::MatrixXd h =
      SelectColumns(rows.rightCols(rows.cols() - estimate_size), used).rowwise() -
      means.transpose();
  return own - h * B.transpose();
}

Pilot RunPilot(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
               const std::vector<std::string>& labels, const Plan& plan, bool held,
               SizeVerdict& v) {
  Pilot pilot;
  v.episodes_per_batch = M;
  v.false_failure_rate = plan.alpha;
  const Eigen::Index d = target.size();
  pilot.available = plan.budget / (static_cast<long long>(plan.streams) * M) - plan.pilot;
  if (held) pilot.available = std::min(pilot.available, kMostHeldEntries / d);
  if (pilot.available < d + 2) {
    v.planned_batches = -1;  // the budget does not even allow a test at this size
    pilot.settled = true;
    return pilot;
  }
  pilot.adjustment.estimate_size = d;
  const Eigen::MatrixXd raw = run.Estimates(size_index, 0, 0, plan.pilot, M);
  pilot.sample = MakeSample(raw.leftCols(d));
  pilot.dependence = FindEntryDependence(pilot.sample.estimates);
  if (plan.controls != nullptr) UseControls(raw, *plan.controls, pilot, v);
  const std::vector<Eigen::Index>& tested = pilot.dependence.independent;
  if (tested.empty()) v.constant_gap = (pilot.sample.mean - target).norm() / target.norm();
  // An entry fixed by the others in every pilot batch whose target breaks that relation (a
  // constant entry off its target among them): an estimator with the target's mean would vary
  // from the relation in fewer than ln(1/α)/n of its batches (else n batches would have shown it
  // with probability ≥ 1 − α), each time by more than gap·n/ln(1/α). Fail: α holds for every
  // estimator whose deviation stays below that bound, and one beyond it is too heavy-tailed for
  // this budget to verify either way.
  const Eigen::Index broken = pilot.dependence.FirstBrokenRelation(target);
  if (broken >= 0) {
    const auto j = static_cast<std::size_t>(
        std::find(pilot.dependence.dependent.begin(), pilot.dependence.dependent.end(), broken) -
        pilot.dependence.dependent.begin());
    v.broken_relation = labels[static_cast<std::size_t>(broken)];
    v.relation_gap = std::abs(target(broken) - pilot.dependence.Predict(j, target));
    v.rare_deviation_bound =
        v.relation_gap * static_cast<double>(plan.pilot) / -std::log(plan.alpha);
    v.p_value = plan.alpha;  // the level at which the rare-deviation bound holds
    v.verdict = Verdict::kFail;
    pilot.settled = true;
    return pilot;
  }
  if (tested.empty()) {  // every entry constant at its target: no test applies, no pass earned
    pilot.settled = true;
    return pilot;
  }
  // A relation that holds in all but a few batches, or a direction whose variance is below
  // T²'s numerical reach: untested, inconclusive (not a pass the sample could not earn).
  const double condition = Condition(pilot.sample.covariance(tested, tested));
  if (!(condition <= kMostTestableCondition)) {
    v.untestable_condition = condition;
    pilot.settled = true;
    return pilot;
  }
  for (const Eigen::Index k : tested) {
    pilot.tested_labels.push_back(labels[static_cast<std::size_t>(k)]);
  }
  pilot.tolerance = plan.tolerance / EmbeddingNorm(pilot.dependence);
  pilot.per_component =
      SelectEntries(plan.per_component, tested) *
      (plan.relative ? 1.0 : PerComponentShrink(pilot.dependence, plan.per_component));
  return pilot;
}

Eigenpair LeadingEigenpair(const Eigen::MatrixXd& S, const std::vector<std::string>& labels) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(S);
  const Eigen::Index d = S.rows();
  const double largest = eig.eigenvalues()(d - 1);  // ascending
  if (!(eig.eigenvalues()(0) * kMostTestableCondition > largest)) {
    Eigen::Index k = 0;
    S.diagonal().minCoeff(&k);
    throw std::invalid_argument(
        "the batch estimates' covariance is singular (smallest variance in " +
        labels[static_cast<std::size_t>(k)] + " = " + FormatNumber(S(k, k)) +
        "): an entry without variance, or one fixed by the others, cannot be tested by T²");
  }
  return {largest, eig.eigenvectors().col(d - 1)};
}

BiasRange RegionRange(const Eigen::VectorXd& error, const Eigen::MatrixXd& S, double lambda_max,
                      double c, double n, const Pilot& pilot, bool relative) {
  if (relative) {
    const double size = error.norm(), radius = std::sqrt(c * lambda_max / n);
    return {.estimate = size / pilot.tolerance,
            .least = std::max(size - radius, 0.0) / pilot.tolerance,
            .largest = (size + radius) / pilot.tolerance};
  }
  const Eigen::ArrayXd size = error.array().abs(), radius = (c * S.diagonal().array() / n).sqrt();
  const Eigen::ArrayXd delta = pilot.per_component.array();
  return {.estimate = (size / delta).maxCoeff(),
          .least = ((size - radius).max(0.0) / delta).maxCoeff(),
          .largest = ((size + radius) / delta).maxCoeff()};
}

void RecordBias(const BiasRange& bias, SizeVerdict& v) {
  v.bias_estimate = bias.estimate;
  v.bias_least = bias.least;
  v.bias_bound = bias.largest;
}

Eigen::VectorXd ZScores(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, double n,
                        const Eigen::VectorXd& target, const std::vector<Eigen::Index>& tested) {
  Eigen::VectorXd z = Eigen::VectorXd::Constant(target.size(), std::nan(""));
  for (const Eigen::Index k : tested) {
    z(k) = (mean(k) - target(k)) / std::sqrt(covariance(k, k) / n);
  }
  return z;
}

Eigen::MatrixXd BoundedCovariance(const Eigen::MatrixXd& S, const Eigen::VectorXd& kurtosis,
                                  double n, double round_off) {
  const double factor = 1.0 + 3.0 * std::sqrt(std::max(kurtosis.maxCoeff() - 1.0, 0.0) / n);
  Eigen::MatrixXd bounded = factor * S;
  bounded.diagonal().array() += n * round_off * round_off + 1e-10 * S.trace();
  return bounded;
}

double DetectableNoncentrality(Eigen::Index n, Eigen::Index d, double alpha, double power) {
  double low = 0.0, high = 1.0;
  while (HotellingPower(n, d, high, alpha) < power) high *= 2.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (low + high);
    (HotellingPower(n, d, mid, alpha) < power ? low : high) = mid;
  }
  return high;
}

}  // namespace natgrad::verify
