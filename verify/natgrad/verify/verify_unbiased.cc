#include "natgrad/verify/verify_unbiased.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/episode_controls.h"
#include "natgrad/verify/matrix_entries.h"

namespace natgrad::verify {
namespace {

// The truncation's shift as a fraction of the tolerance beyond which it refuses.
constexpr double kTruncationShare = 0.01;
// The share of the budget that a pilot grown for the control variates may take, at most.
constexpr long long kPilotShare = 40;

BatchDraw Draw(const BatchEstimator& estimator, const Problem& problem) {
  return [&estimator, &problem](RandomSeed first, int episodes) {
    return estimator(problem.Sample(first, episodes));
  };
}

// [ĝ; h] for the control blocks.
BatchDraw DrawWithControls(const BatchEstimator& estimator, const Problem& problem,
                           std::vector<EpisodeControl> blocks) {
  return [&estimator, &problem, blocks = std::move(blocks)](RandomSeed first, int episodes) {
    const EpisodeBatch batch = problem.Sample(first, episodes);
    const Eigen::VectorXd g = estimator(batch);
    const Eigen::VectorXd h = ControlValues(batch, problem, blocks);
    Eigen::VectorXd drawn(g.size() + h.size());
    drawn << g, h;
    return drawn;
  };
}

// The pilot grows to fit all the problem's controls while its batches, at all sizes, take at
// most 2.5 % of the budget; the controls are then those that the pilot fits.
EpisodeControlSet ProblemControls(const Problem& problem, VerdictOptions& o) {
  const std::vector<EpisodeControl> offered = OfferedControls(problem);
  const std::vector<int>& sizes = o.batch_sizes.empty() ? MeanBatchSizes() : o.batch_sizes;
  long long episodes_per_pilot_batch = 0;
  for (int M : sizes) episodes_per_pilot_batch += M;
  const long long affordable = o.max_episodes / (kPilotShare * episodes_per_pilot_batch);
  o.pilot_batches = static_cast<int>(std::max<long long>(
      o.pilot_batches, std::min(PilotForControls(problem, offered), affordable)));
  return FitControls(problem, offered, o.pilot_batches);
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
  const ProblemTargets& t = problem.targets();
  options.Validate(t.gradient.size());
  RequireShortTruncation(problem, options);
  // A correct estimator's mean on truncated episodes is ∇J_N = ∇J + shift: the test is centred
  // there, its tolerance narrowed by the shift, so that a pass still bounds the bias from ∇J.
  const Eigen::VectorXd mean = t.gradient + t.truncation_bias;
  VerdictOptions o = options;
  if (o.absolute_tolerance.size() == 0) {
    o.relative_tolerance =
        (o.relative_tolerance * t.gradient.norm() - t.truncation_bias.norm()) / mean.norm();
  } else {
    o.absolute_tolerance -= t.truncation_bias.cwiseAbs();
  }
  return VerifyExpectation(estimator, problem, mean, o);
}

VerdictReport VerifyExpectation(const BatchEstimator& estimator, const Problem& problem,
                                const Eigen::VectorXd& target, const VerdictOptions& options) {
  RequireTarget(target, problem);
  VerdictOptions o = options;
  const EpisodeControlSet controls = ProblemControls(problem, o);
  if (!options.control_variates || controls.blocks.empty()) {
    return VerifyMean(Draw(estimator, problem), target, problem.labels(), options);
  }
  return VerifyMeanWithControls(DrawWithControls(estimator, problem, controls.blocks),
                                controls.variates, target, problem.labels(), o);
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
