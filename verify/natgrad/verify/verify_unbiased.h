// The verdict on an episodic gradient estimator for an LQ problem: is it unbiased for the
// closed-form ∇_θ J_N, to within the tolerance of the options (verdict.h)? Batches of episodes
// are drawn from the problem's sampler with streams of the options' seed, so a report is
// replayed by its seed.
#ifndef NATGRAD_VERIFY_VERIFY_UNBIASED_H_
#define NATGRAD_VERIFY_VERIFY_UNBIASED_H_

#include <string>
#include <vector>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

// The names of θ = [vec K (row-major); η]: "K[i][j]", then "eta[i]".
[[nodiscard]] std::vector<std::string> ThetaLabels(const GaussianLinearPolicy& policy);

// @throws std::invalid_argument as VerifyMean, or for a horizon < 0.
[[nodiscard]] VerdictReport VerifyUnbiased(const EpisodicGradientEstimator& estimator,
                                           const EpisodicLqProblem& problem,
                                           const VerdictOptions& options);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_VERIFY_UNBIASED_H_
