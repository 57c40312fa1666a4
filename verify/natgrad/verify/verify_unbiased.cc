#include "natgrad/verify/verify_unbiased.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/matrix_entries.h"

namespace natgrad::verify {
namespace {

// The truncation's shift as a fraction of the tolerance beyond which it refuses.
constexpr double kTruncationShare = 0.01;

BatchDraw Draw(const BatchEstimator& estimator, const Problem& problem) {
  return [&estimator, &problem](RandomSeed first, int episodes) {
    return estimator(problem.Sample(first, episodes));
  };
}

// The control variates the harness knows for every Problem: natgrad's GPOMDP (leave-one-out
// optimal baseline; no baseline for one episode), whose mean is ∇J_N exactly (the gradient
// plus the truncation's shift), and the batch's mean score sum Σ_t ∇log π_t, whose mean is 0.
// Both when the pilot has 10 batches per control and one, the GPOMDP alone when it has that
// for it, none below: B's d × c entries are fit on the pilot, and a poorly fit B gives back
// what the controls remove. None on a user's sampler's batches, whose means may differ.
constexpr int kPilotBatchesPerControl = 10;

ControlVariates ProblemControls(const Problem& problem, const VerdictOptions& o) {
  const ProblemTargets& t = problem.targets();
  const Eigen::Index d = t.gradient.size();
  const long long pilot = std::max<long long>(o.pilot_batches, d + 2);
  ControlVariates controls;
  if (!problem.natgrads_sampler() || pilot < kPilotBatchesPerControl * (d + 1)) return controls;
  controls.names.push_back("natgrad's GPOMDP (mean ∇J_N)");
  controls.means = t.gradient + t.truncation_bias;
  if (pilot >= kPilotBatchesPerControl * (2 * d + 1)) {
    controls.names.push_back("the score sums Σ_t ∇log π_t (mean 0)");
    controls.means.conservativeResize(2 * d);
    controls.means.tail(d).setZero();
  }
  return controls;
}

// The draw of [ĝ; h] for those controls.
BatchDraw DrawWithControls(const BatchEstimator& estimator, const Problem& problem,
                           Eigen::Index controls) {
  return [&estimator, &problem, controls](RandomSeed first, int episodes) {
    const EpisodeBatch batch = problem.Sample(first, episodes);
    const Eigen::VectorXd g = estimator(batch);
    const Eigen::Index d = static_cast<Eigen::Index>(problem.labels().size());
    Eigen::VectorXd drawn(g.size() + controls);
    drawn.head(g.size()) = g;
    drawn.segment(g.size(), d) =
        EstimateGpomdp(batch.scored, episodes >= 2 ? Baseline::kOptimal : Baseline::kNone).gradient;
    if (controls == 2 * d) {
      Eigen::VectorXd score_sum = Eigen::VectorXd::Zero(d);
      for (const EpisodeScores& e : batch.scored) score_sum += e.scores.rowwise().sum();
      drawn.tail(d) = score_sum / static_cast<double>(episodes);
    }
    return drawn;
  };
}

void RequireTarget(const Eigen::VectorXd& target, const Problem& problem) {
  if (target.size() != static_cast<Eigen::Index>(problem.labels().size())) {
    throw std::invalid_argument(problem.description() + ": the target has " +
                                std::to_string(target.size()) + " entries, the parameters " +
                                std::to_string(problem.labels().size()) +
                                (target.size() == 0 ? " (a target that needs a regular Fisher "
                                                      "matrix is empty where it is singular)"
                                                    : ""));
  }
}

// Refuses a truncation whose shift the test could see (see VerifyUnbiased).
void RequireShortTruncation(const Problem& problem, const VerdictOptions& o) {
  const Eigen::VectorXd& shift = problem.targets().truncation_bias;
  const double share =
      o.absolute_tolerance.size() == 0
          ? shift.norm() / (o.relative_tolerance * problem.targets().gradient.norm())
          : shift.cwiseAbs().cwiseQuotient(o.absolute_tolerance).maxCoeff();
  if (share > kTruncationShare) {
    throw std::invalid_argument(
        problem.description() + ": the truncation shifts ∇J_N from ∇J by " +
        FormatNumber(100.0 * share) +
        " % of the tolerance (at most 1 % is allowed): lengthen the episodes");
  }
}

}  // namespace

VerdictReport VerifyUnbiased(const BatchEstimator& estimator, const Problem& problem,
                             const VerdictOptions& options) {
  options.Validate(problem.targets().gradient.size());
  RequireShortTruncation(problem, options);
  return VerifyExpectation(estimator, problem, problem.targets().gradient, options);
}

VerdictReport VerifyExpectation(const BatchEstimator& estimator, const Problem& problem,
                                const Eigen::VectorXd& target, const VerdictOptions& options) {
  RequireTarget(target, problem);
  const ControlVariates controls = ProblemControls(problem, options);
  if (!options.control_variates || controls.means.size() == 0) {
    return VerifyMean(Draw(estimator, problem), target, problem.labels(), options);
  }
  return VerifyMeanWithControls(DrawWithControls(estimator, problem, controls.means.size()),
                                controls, target, problem.labels(), options);
}

VerdictReport VerifyConsistent(const BatchEstimator& estimator, const Problem& problem,
                               const Eigen::VectorXd& limit, const VerdictOptions& options) {
  RequireTarget(limit, problem);
  return VerifyLimit(Draw(estimator, problem), limit, problem.labels(), options);
}

VerdictReport VerifyFisher(const MatrixEstimator& estimator, const Problem& problem,
                           const VerdictOptions& options) {
  const Eigen::MatrixXd& F = problem.targets().fisher;
  if (F.size() == 0) throw std::invalid_argument(problem.description() + ": no Fisher matrix");
  return VerifyMean(
      [&estimator, &problem, &F](RandomSeed first, int episodes) {
        const Eigen::MatrixXd estimate = estimator(problem.Sample(first, episodes));
        if (estimate.rows() != F.rows() || estimate.cols() != F.cols()) {
          throw std::invalid_argument(
              "the Fisher estimate of " + std::to_string(episodes) + " episodes at stream " +
              std::to_string(first.stream) + " is " + std::to_string(estimate.rows()) + "x" +
              std::to_string(estimate.cols()) + ", the parameters " + std::to_string(F.rows()));
        }
        return UpperTriangle(estimate);
      },
      UpperTriangle(F), UpperTriangleLabels(problem.labels()), options);
}

}  // namespace natgrad::verify
