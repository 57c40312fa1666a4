// Point the harness at an estimator: CheckUnbiased draws independent batches of episodes of an
// LQ problem, applies the estimator to each batch, and tests the mean of the batch estimates
// against the closed-form ∇J_N with Hotelling's T² (docs/verification.md shows how to wire in
// an estimator of your own). CheckFisherUnbiased does the same for a per-episode estimate of
// the summed Fisher matrix F_N = Σ_t E[F(θ, x_t)].
#ifndef NATGRAD_VERIFY_CHECK_UNBIASED_H_
#define NATGRAD_VERIFY_CHECK_UNBIASED_H_

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/verify/mean_tests.h"

namespace natgrad::verify {

struct EpisodicLqProblem {
  LinearQuadraticSystem system;
  GaussianLinearPolicy policy;
  int horizon;  // N: episodes have costs c_0 … c_N
};

struct UnbiasedCheckOptions {
  int batches = 200;            // n of the T² test
  int episodes_per_batch = 20;  // what one call of the estimator sees
  double false_failure_rate = 1e-4;
  std::uint64_t seed = 1;  // batch b, episode e draws from RandomStream(seed, b·M + e)

  // @throws std::invalid_argument naming the field: batches ≥ 2, episodes_per_batch ≥ 1,
  //   false_failure_rate ∈ (0, 1).
  void Validate() const;
};

// Maps one batch of episodes of `policy` (discount γ) to an estimate of ∇_θ J_N.
using EpisodicGradientEstimator = std::function<Eigen::VectorXd(
    const std::vector<Episode>&, const GaussianLinearPolicy&, double gamma)>;
// Maps one episode to an estimate of F_N.
using EpisodicFisherEstimator =
    std::function<Eigen::MatrixXd(const Episode&, const GaussianLinearPolicy&)>;

// The core of the checks below, for any problem whose estimates the caller draws: the mean of
// estimate_batch(0 … batches − 1) against `target` by Hotelling's T² at the given rate (the
// movement-primitive task of natgrad/dmp/ uses it directly).
// @throws std::invalid_argument if batches < 2 or an estimate has the wrong size or is not
//   finite.
using BatchEstimate = std::function<Eigen::VectorXd(int batch)>;
[[nodiscard]] MeanTestResult CheckMeanOfBatches(const BatchEstimate& estimate_batch,
                                                const Eigen::VectorXd& target, int batches,
                                                double false_failure_rate);

// The same for estimates some of whose entries are exact affine functions of others (structural
// zeros, constants, entries confined to a subspace), whose covariance is therefore singular: a
// linearly independent subset of the entries (rank-revealing QR of the batch estimates) is
// tested by Hotelling's T²; every other entry is an exact affine function of that subset, and
// the target must satisfy the same relation to 1e-8 relative, or the result is rejected with
// p = 0. @throws as CheckMeanOfBatches.
[[nodiscard]] MeanTestResult CheckMeanOfDependentBatches(const BatchEstimate& estimate_batch,
                                                         const Eigen::VectorXd& target, int batches,
                                                         double false_failure_rate);

// CheckMeanOfDependentBatches for a symmetric matrix estimate, on its upper triangle.
// @throws std::invalid_argument if batches < 2 or an estimate has the wrong size or is not
//   finite.
using BatchMatrixEstimate = std::function<Eigen::MatrixXd(int batch)>;
[[nodiscard]] MeanTestResult CheckSymmetricMeanOfBatches(const BatchMatrixEstimate& estimate_batch,
                                                         const Eigen::MatrixXd& target, int batches,
                                                         double false_failure_rate);

// @throws std::invalid_argument for options out of range or an estimate of the wrong size or
//   not finite.
[[nodiscard]] MeanTestResult CheckUnbiased(const EpisodicGradientEstimator& estimator,
                                           const EpisodicLqProblem& problem,
                                           const UnbiasedCheckOptions& options);

// The same against any target vector (for instance eNAC's E[ψR], Σ_t γ^{2t}∂_t J).
// @throws std::invalid_argument as CheckUnbiased, or if the target's size differs.
[[nodiscard]] MeanTestResult CheckEstimateMean(const EpisodicGradientEstimator& estimator,
                                               const EpisodicLqProblem& problem,
                                               const Eigen::VectorXd& target,
                                               const UnbiasedCheckOptions& options);

// Tested as CheckSymmetricMeanOfBatches does (dependent entries: a constant F_ηη, one action's
// gain block proportional to another's).
[[nodiscard]] MeanTestResult CheckFisherUnbiased(const EpisodicFisherEstimator& estimator,
                                                 const EpisodicLqProblem& problem,
                                                 const UnbiasedCheckOptions& options);

// The same against any target matrix (for instance the infinite-horizon F(θ) for a
// discounted per-episode estimate). @throws std::invalid_argument if the target's size differs.
[[nodiscard]] MeanTestResult CheckFisherMean(const EpisodicFisherEstimator& estimator,
                                             const EpisodicLqProblem& problem,
                                             const Eigen::MatrixXd& target,
                                             const UnbiasedCheckOptions& options);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_CHECK_UNBIASED_H_
