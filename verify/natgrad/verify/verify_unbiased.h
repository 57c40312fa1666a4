// Point the harness at an estimator of one's own: an estimator is a function of one batch of a
// Problem's episodes (problem.h); the checks below draw batches with streams of the options'
// seed and give a verdict with power (verdict.h) against the problem's exact targets:
//
//   VerifyUnbiased     E[estimate] = ∇J (targets().gradient);
//   VerifyExpectation  E[estimate] = any exact vector (eNAC's E[ψR], a gradient of another
//                      criterion);
//   VerifyConsistent   estimates converge to an exact limit as the batch grows (eNAC's w to
//                      targets().episodic_nac_limit, a regression to its population solution);
//   VerifyFisher       E[matrix estimate] = targets().fisher, on the upper triangle, entries
//                      named by parameter pairs "(K[0][1], eta[0])" in row order.
//
// natgrad's own estimators fit without adapters beyond binding their options, e.g.
//   [](const EpisodeBatch& b) { return EstimateGpomdp(b.scored, Baseline::kOptimal).gradient; }
#ifndef NATGRAD_VERIFY_VERIFY_UNBIASED_H_
#define NATGRAD_VERIFY_VERIFY_UNBIASED_H_

#include <functional>

#include <Eigen/Core>

#include "natgrad/verify/problem.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

// Maps one batch of episodes to an estimate with one entry per parameter.
using BatchEstimator = std::function<Eigen::VectorXd(const EpisodeBatch&)>;
// Maps one batch of episodes to a symmetric d × d estimate (d parameters).
using MatrixEstimator = std::function<Eigen::MatrixXd(const EpisodeBatch&)>;

// The verdict on E[estimate] = targets().gradient, batches of options.batch_sizes episodes.
// For a problem whose episodes truncate an infinite horizon, the horizon must be long enough
// that the truncation's exact shift of an unbiased ∇J_N estimator stays within 1 % of the
// tolerance; the test is then centred on ∇J_N = ∇J + shift, what a correct estimator's mean
// is (the control variates make even that shift visible), with the tolerance less the shift's
// norm (per component, its size), so that a pass bounds the bias from ∇J by the tolerance.
// @throws std::invalid_argument as VerifyMean, or for a horizon too short, naming the shift.
[[nodiscard]] VerdictReport VerifyUnbiased(const BatchEstimator& estimator, const Problem& problem,
                                           const VerdictOptions& options);

// The verdict on E[estimate] = target, any exact vector of the problem's parameter count.
// @throws std::invalid_argument as VerifyMean.
[[nodiscard]] VerdictReport VerifyExpectation(const BatchEstimator& estimator,
                                              const Problem& problem, const Eigen::VectorXd& target,
                                              const VerdictOptions& options);

// VerifyLimit's verdict on lim E[estimate of n episodes] = limit, n over options.batch_sizes
// (default 10(d + 1), ConsistencyBatchSize; each tested by the pair of batches of 2n and n
// episodes, 3n a draw).
// @throws std::invalid_argument as VerifyLimit, or for an empty limit (a target the problem
//   could not compute because its Fisher matrix is singular).
[[nodiscard]] VerdictReport VerifyConsistent(const BatchEstimator& estimator,
                                             const Problem& problem, const Eigen::VectorXd& limit,
                                             const VerdictOptions& options);

// The verdict on E[estimate] = targets().fisher (F_N for the finite-horizon families and the
// reaching task; for the truncating families the normalised F of eq. 18, which a per-episode
// estimate reaches up to O(γ^N)). Entries that are exact affine functions of others in every
// batch (a constant F_ηη of a summed point Fisher, proportional gain blocks, the symmetric
// structure of the score) are checked as relations, the rest by T² (VerifyMean); the tolerance
// is relative, to the norm of the upper triangle.
// @throws std::invalid_argument as VerifyMean, if an estimate is not d × d (naming the batch
//   and the shape), or for absolute tolerances with dependent entries.
[[nodiscard]] VerdictReport VerifyFisher(const MatrixEstimator& estimator, const Problem& problem,
                                         const VerdictOptions& options);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_VERIFY_UNBIASED_H_
