// The fixed-size design: pilot, plan, one test of the planned batches.
#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include "natgrad/verify/confidence_sequence.h"
#include "natgrad/verify/dependent_entries.h"
#include "natgrad/verify/mean_tests.h"
#include "natgrad/verify/size_test.h"

namespace natgrad::verify {
namespace {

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

}  // namespace

SizeVerdict TestFixedSize(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
                          const std::vector<std::string>& labels, const Plan& plan) {
  SizeVerdict v;
  const Pilot pilot = RunPilot(run, size_index, M, target, labels, plan, true, v);
  if (pilot.settled) return v;
  const std::vector<Eigen::Index>& tested = pilot.dependence.independent;
  const auto r = static_cast<Eigen::Index>(tested.size());

  // Batches at which the bias bound fits the tolerance and T² detects δ (norm: via λ_max;
  // per component: the worst S_kk/δ_k²).
  const Eigen::MatrixXd pilot_centred = SelectColumns(pilot.sample.centred, tested);
  double spread = 0.0;  // the variance bound over the squared tolerance, worst direction
  if (plan.relative) {
    const Eigenpair leading =
        LeadingEigenpair(pilot.sample.covariance(tested, tested), pilot.tested_labels);
    spread = UpperVariance(pilot_centred * leading.vector) / (pilot.tolerance * pilot.tolerance);
  } else {
    for (Eigen::Index k = 0; k < r; ++k) {
      spread = std::max(spread, UpperVariance(pilot_centred.col(k)) /
                                    (pilot.per_component(k) * pilot.per_component(k)));
    }
  }
  // In double until it is known to fit: a plan past any budget must not wrap round. At least
  // the pilot's batches: the plan's quantiles are large-sample ones, and a plan of a few
  // batches (a variance the control variates have all but removed) would meet T²'s small-n
  // quantiles instead and be inconclusive.
  const double needed = std::ceil(NeededNoncentrality(plan, r) * spread);
  v.planned_batches =
      needed > static_cast<double>(kMostEpisodes)
          ? kMostEpisodes
          : std::max(plan.pilot, static_cast<long long>(needed));  // plan.pilot ≥ d + 2
  v.batches = std::min(v.planned_batches, pilot.available);

  const Sample t = MakeSample(pilot.Tested(run.Estimates(size_index, 1, 0, v.batches, M)));
  // A relation of the pilot that the tested batches break was the pilot's accident (an event
  // too rare for its batches): its plan and the entries it tested are not to be trusted.
  const Eigen::Index broken_in_sample = pilot.dependence.FirstBrokenRelation(t.mean);
  if (broken_in_sample >= 0) {
    v.pilot_missed = labels[static_cast<std::size_t>(broken_in_sample)];
    return v;  // inconclusive
  }
  const double n = static_cast<double>(v.batches);
  RunningMoments tested_moments(r);
  tested_moments.Add(SelectColumns(t.estimates, tested));
  const Eigen::MatrixXd S =
      BoundedCovariance(t.covariance(tested, tested), tested_moments.Kurtosis(), n, plan.round_off);
  const double lambda_max = LeadingEigenpair(S, pilot.tested_labels).value;
  const Eigen::VectorXd error = SelectEntries(t.mean - target, tested);
  v.mean = t.mean;
  v.z_scores = ZScores(t.mean, t.covariance, n, target, tested);
  // Hotelling's T² with the bounded covariance.
  v.p_value = HotellingPValue(n * error.dot(S.llt().solve(error)), n, static_cast<double>(r));
  const double c_beta = HotellingQuantile(n, static_cast<double>(r), plan.beta);
  RecordBias(RegionRange(error, S, lambda_max, c_beta, n, pilot, plan.relative), v);
  // T²'s noncentrality for a bias b is n·bᵀS⁻¹b ≥ n‖b‖²/λ_max, and ≥ n·b_k²/S_kk for a bias
  // in component k alone: the detectable bias, relative to the tolerance, from those bounds.
  const double detectable =
      DetectableNoncentrality(static_cast<Eigen::Index>(v.batches), r, plan.alpha, 1.0 - plan.beta);
  v.detectable_bias =
      RegionRange(Eigen::VectorXd::Zero(r), S, lambda_max, detectable, n, pilot, plan.relative)
          .largest;
  v.verdict = v.p_value < plan.alpha && error.norm() > plan.round_off ? Verdict::kFail
              : v.bias_bound <= 1.0 && v.detectable_bias <= 1.0       ? Verdict::kPass
                                                                      : Verdict::kInconclusive;
  plan.clock.Report(v, run.episodes());
  return v;
}

}  // namespace natgrad::verify
