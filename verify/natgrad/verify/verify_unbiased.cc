#include "natgrad/verify/verify_unbiased.h"

#include <cmath>
#include <stdexcept>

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
  return VerifyMean(Draw(estimator, problem), target, problem.labels(), options);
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
