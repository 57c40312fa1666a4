// The anytime-valid design (size_test.h): two confidence sequences for the mean of the tested
// entries, one at rate α for "fail", one at rate β for "pass", looked at after growing numbers
// of tested batches. Under "bias = 0" the target leaves the α sequence at some look with
// probability at most α; with a bias beyond δ the mean μ lies outside the tolerance region, so
// the β sequence lies inside that region at some look only if μ left the sequence: probability
// at most β. Neither rate depends on when the looks are taken or when the run stops.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <boost/math/distributions/normal.hpp>

#include "natgrad/verify/confidence_sequence.h"
#include "natgrad/verify/size_test.h"

namespace natgrad::verify {
namespace {

// Looks after n₀ tested batches (the pilot's count, at least 10 per tested entry and two: the
// plug-in covariance then has the pilot's accuracy), then after every 25 % more, and at the
// budget's end. A look costs one r × r
// factorisation; the batches between looks are drawn together, at most kMostBatchesBetweenLooks
// (their estimates are folded into running moments and dropped: the sequence holds no batch).
constexpr double kLookGrowth = 1.25;

constexpr long long kMostBatchesBetweenLooks = 1 << 16;

// The batches at which an unbiased estimator's β sequence fits the tolerance: its error is
// about √(tr S/n) (or √(S_kk/n)), the sequence's radius √(λ_max·u*/n) (or √(S_kk·u*/n)), u* the
// least threshold of the β boundary.
double BatchesToPass(const Eigen::MatrixXd& S, const Pilot& pilot, bool relative,
                     double least_threshold) {
  if (relative) {
    const double lambda = LeadingEigenpair(S, pilot.tested_labels).value;
    return std::pow(std::sqrt(S.trace()) + std::sqrt(lambda * least_threshold), 2) /
           (pilot.tolerance * pilot.tolerance);
  }
  return (S.diagonal().array() * std::pow(1.0 + std::sqrt(least_threshold), 2) /
          pilot.per_component.array().square())
      .maxCoeff();
}

}  // namespace

SizeVerdict TestSequentially(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
                             const std::vector<std::string>& labels, const Plan& plan) {
  SizeVerdict v;
  const Pilot pilot = RunPilot(run, size_index, M, target, labels, plan, false, v);
  if (pilot.settled) return v;
  const std::vector<Eigen::Index>& tested = pilot.dependence.independent;
  const auto r = static_cast<Eigen::Index>(tested.size());
  const Eigen::VectorXd tested_target = SelectEntries(target, tested);

  // Both sequences are tightest where the pilot expects a correct estimator to pass.
  const long long first_look =
      std::min(pilot.available, std::max<long long>(plan.pilot, 10 * (r + 2)));
  const double least_threshold = MixtureBoundary(plan.beta, r, 1.0).SmallestThreshold();
  const double planned = std::clamp(
      BatchesToPass(pilot.sample.covariance(tested, tested), pilot, plan.relative, least_threshold),
      static_cast<double>(first_look), static_cast<double>(pilot.available));
  const MixtureBoundary fail_boundary(plan.alpha, r, planned);
  const MixtureBoundary pass_boundary(plan.beta, r, planned);
  const double power_z =
      boost::math::quantile(boost::math::normal_distribution<double>(), 1.0 - plan.beta);

  RunningMoments moments(target.size());
  long long look = first_look;
  Eigen::MatrixXd S;
  while (true) {
    while (moments.count() < look) {
      const long long count = std::min(look - moments.count(), kMostBatchesBetweenLooks);
      moments.Add(pilot.Tested(run.Estimates(size_index, 1, moments.count(), count, M)));
    }
    const long long n = moments.count();
    const double nn = static_cast<double>(n);
    // A relation of the pilot that the tested batches break was the pilot's accident (an event
    // too rare for its batches): the entries it tested are not to be trusted.
    const Eigen::Index broken_in_sample = pilot.dependence.FirstBrokenRelation(moments.mean());
    if (broken_in_sample >= 0) {
      v.pilot_missed = labels[static_cast<std::size_t>(broken_in_sample)];
      v.batches = n;
      return v;  // inconclusive
    }
    const Eigen::MatrixXd covariance = moments.Covariance();
    S = BoundedCovariance(covariance(tested, tested), SelectEntries(moments.Kurtosis(), tested), nn,
                          plan.round_off);
    const double lambda_max = LeadingEigenpair(S, pilot.tested_labels).value;
    const Eigen::VectorXd error = SelectEntries(moments.mean(), tested) - tested_target;
    const double t2 = nn * error.dot(S.llt().solve(error));
    v.p_value = std::min(v.p_value, fail_boundary.PValue(t2, n));
    const double pass_threshold = pass_boundary.Threshold(n);
    RecordBias(RegionRange(error, S, lambda_max, pass_threshold, nn, pilot, plan.relative), v);
    // The bias the α boundary detects at power ≈ 1 − β at this look (T² ≈ noncentrality).
    v.detectable_bias = RegionRange(Eigen::VectorXd::Zero(r), S, lambda_max,
                                    std::pow(std::sqrt(fail_boundary.Threshold(n)) + power_z, 2),
                                    nn, pilot, plan.relative)
                            .largest;
    v.batches = n;
    v.mean = moments.mean();
    v.z_scores = ZScores(v.mean, covariance, nn, target, tested);
    plan.clock.Report(v, run.episodes());
    if (v.p_value < plan.alpha && error.norm() > plan.round_off) {
      v.verdict = Verdict::kFail;
      break;
    }
    if (v.bias_bound <= 1.0) {
      v.verdict = Verdict::kPass;
      break;
    }
    if (plan.clock.OutOfTime()) {
      v.out_of_time = true;
      break;
    }
    if (n >= pilot.available) break;
    look = std::min(pilot.available,
                    std::max(n + 1, static_cast<long long>(std::ceil(kLookGrowth * nn))));
  }
  // Decided: the batches it took; undecided: what the last look's spread says a pass needs.
  v.planned_batches =
      v.verdict != Verdict::kInconclusive
          ? v.batches
          : std::max(v.batches + 1,
                     static_cast<long long>(std::min(
                         static_cast<double>(kMostEpisodes),
                         std::ceil(BatchesToPass(S, pilot, plan.relative, least_threshold)))));
  return v;
}

}  // namespace natgrad::verify
