// One batch size's test inside VerifyMean (verdict.h), in its two designs: a fixed size
// planned from a pilot, or a sequence of looks that stops once the evidence suffices. Both
// start the same way: a pilot finds the entries fixed by others (checked as relations) and
// sizes the rest; both judge the tested batches only, never the pilot's. Private to verdict.cc.
#ifndef NATGRAD_VERIFY_SIZE_TEST_H_
#define NATGRAD_VERIFY_SIZE_TEST_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "natgrad/math/work_sharing.h"
#include "natgrad/verify/dependent_entries.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

// The verdict's wall-clock budget and progress report (VerdictOptions::max_seconds, progress;
// the options, which hold the report, outlive the verdict: it is never copied, which for a
// Python callable would need the GIL).
class VerdictClock {
 public:
  VerdictClock(double max_seconds, const std::function<void(const VerdictProgress&)>& progress)
      : max_seconds_(max_seconds), progress_(&progress) {}
  [[nodiscard]] double Seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  [[nodiscard]] bool OutOfTime() const { return max_seconds_ > 0.0 && Seconds() >= max_seconds_; }
  // Calls the progress report, if any, with where size v stands.
  void Report(const SizeVerdict& v, long long episodes) const {
    if (*progress_) {
      (*progress_)({.episodes_per_batch = v.episodes_per_batch,
                    .batches = v.batches,
                    .episodes = episodes,
                    .p_value = v.p_value,
                    .bias_bound = v.bias_bound,
                    .seconds = Seconds()});
    }
  }

 private:
  double max_seconds_;
  const std::function<void(const VerdictProgress&)>* progress_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// What the run is judged on, shared by every batch size.
struct Plan {
  bool relative;
  double tolerance;               // δ·‖target‖ (relative)
  Eigen::VectorXd per_component;  // δ_k (absolute)
  double alpha, beta;
  long long budget;  // episodes per batch size
  long long pilot;   // pilot batches
  int streams;       // episodes drawn per episode of the batch (3 for VerifyLimit's pair)
  // The resolution, 1e-9·‖target‖: a mean within it of the target is round-off, never a fail
  // (a nearly exact estimator, eNAC's w on a one-parameter case, has round-off both in its mean
  // and in its spread, and T² would see the one against the other), and no direction's
  // standard error is taken below it (BoundedCovariance).
  double round_off;
  const ControlVariates* controls;  // null: none
  VerdictClock clock;
};

struct Sample {
  Eigen::MatrixXd estimates;  // one batch estimate a row
  Eigen::VectorXd mean;
  Eigen::MatrixXd centred;     // the estimates minus their mean
  Eigen::MatrixXd covariance;  // of one batch estimate
};

// The sample of these rows (one estimate a row).
Sample MakeSample(Eigen::MatrixXd rows);

// Draws batch estimates with streams that depend only on (size, phase, batch index).
class Run {
 public:
  // `controls`: the entries of h after ĝ's in every draw.
  Run(const BatchDraw& draw, const Eigen::VectorXd& target, const std::vector<std::string>& labels,
      std::uint64_t seed, int streams, Eigen::Index controls, const WorkSharing* sharing);

  // Batches first … first + count − 1 of size index s and phase p (0 pilot, 1 test) of M
  // episodes: the rows [ĝ; h].
  Eigen::MatrixXd Estimates(std::size_t size_index, int phase, long long first, long long count,
                            int episodes);
  [[nodiscard]] long long episodes() const { return episodes_; }

 private:
  const BatchDraw& draw_;
  const Eigen::VectorXd& target_;
  const std::vector<std::string>& labels_;
  const std::uint64_t seed_;
  const int streams_;
  const Eigen::Index controls_;
  const WorkSharing* sharing_;
  long long episodes_ = 0;
};

// The tested statistic ĝ − B(h − E h) of rows [ĝ; h], on the entries `used` of h; ĝ itself
// where B is empty (no controls).
struct ControlAdjustment {
  Eigen::Index estimate_size = 0;  // entries of ĝ
  Eigen::MatrixXd B;
  std::vector<Eigen::Index> used;
  Eigen::VectorXd means;  // E h of the used entries

  [[nodiscard]] Eigen::MatrixXd Tested(const Eigen::MatrixXd& rows) const;
};

// The pilot's findings at one size, or the verdict it settled (no room in the budget, or
// nothing varies).
struct Pilot {
  bool settled = false;
  long long available = 0;  // tested batches the budget allows
  Sample sample;            // of the tested statistic, ĝ − B(h − E h) or ĝ
  EntryDependence dependence;
  std::vector<std::string> tested_labels;  // of dependence.independent
  double tolerance = 0.0;         // for the tested entries' bias (relative): δ‖target‖/‖L‖
  Eigen::VectorXd per_component;  // δ_k of the tested entries (absolute)
  ControlAdjustment adjustment;   // what the tested batches are turned into

  [[nodiscard]] Eigen::MatrixXd Tested(const Eigen::MatrixXd& rows) const {
    return adjustment.Tested(rows);
  }
};

// Fills in v's batch size and rate, and v's verdict if the pilot settles it. `held`: whether the
// design holds every tested batch (a cap of kMostHeldEntries entries).
Pilot RunPilot(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
               const std::vector<std::string>& labels, const Plan& plan, bool held, SizeVerdict& v);

struct Eigenpair {
  double value;
  Eigen::VectorXd vector;
};

// The largest eigenvalue of a covariance and its direction; @throws if the covariance is
// singular (a component without variance cannot be tested by T²), naming the component.
Eigenpair LeadingEigenpair(const Eigen::MatrixXd& S, const std::vector<std::string>& labels);

// The size of a bias b as a fraction of the tolerance (‖b‖/tolerance, or per component the
// worst |b_k|/δ_k): at b = `error`, and its least and largest over the region
// {b : n·(b − error)ᵀS⁻¹(b − error) ≤ c}, bounded through the ball of radius √(c·λ_max/n)
// about `error` that holds the region (per component: the box |b_k − error_k| ≤ √(c·S_kk/n)).
// With a zero error, `largest` is the bias a boundary c reaches in its least favourable
// direction.
struct BiasRange {
  double estimate = 0.0, least = 0.0, largest = 0.0;
};
BiasRange RegionRange(const Eigen::VectorXd& error, const Eigen::MatrixXd& S, double lambda_max,
                      double c, double n, const Pilot& pilot, bool relative);
// v's bias estimate and its interval from the pass test's region.
void RecordBias(const BiasRange& bias, SizeVerdict& v);

// (mean − target)/standard error of the tested entries; NaN for the dependent ones.
Eigen::VectorXd ZScores(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance, double n,
                        const Eigen::VectorXd& target, const std::vector<Eigen::Index>& tested);

// Batch estimates are heavy-tailed (products of scores and costs; more so once control
// variates have removed their near-normal part), and at a few hundred batches the sample
// variance of such an entry runs below the truth often enough to fail a correct estimator.
// Both designs test with the variance raised to an upper confidence bound, 3 standard errors
// of s² from the largest kurtosis κ of the tested entries: S·(1 + 3·√((κ − 1)/n)), a factor
// that falls to 1 as n grows (30 % at 200 normal batches, 4 % at 10⁴). One factor for all of S:
// scaling entries apart would tilt a nearly degenerate direction and let T² see ordinary
// sampling error along it.
// It also floors the standard error of the mean in every direction at the round-off (Plan's)
// and the variance at 1e-10 of tr S: an entry nearly fixed by others in the tested batches
// (a spread of 1e-17 where the pilot saw more) would otherwise make S singular, or let T² see
// round-off along that direction.
Eigen::MatrixXd BoundedCovariance(const Eigen::MatrixXd& S, const Eigen::VectorXd& kurtosis,
                                  double n, double round_off);

// The noncentrality that T² at rate α with n samples in d dimensions detects with
// probability `power`.
double DetectableNoncentrality(Eigen::Index n, Eigen::Index d, double alpha, double power);

// The pilot's, plan's and T²'s test at one fixed size (verdict.h's fixed_size design).
SizeVerdict TestFixedSize(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
                          const std::vector<std::string>& labels, const Plan& plan);

// The anytime-valid design (confidence_sequence.h): looks after growing numbers of batches,
// "fail" once the target leaves the α sequence, "pass" once the β sequence lies inside the
// tolerance, "inconclusive" when the budget ends first.
SizeVerdict TestSequentially(Run& run, std::size_t size_index, int M, const Eigen::VectorXd& target,
                             const std::vector<std::string>& labels, const Plan& plan);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_SIZE_TEST_H_
