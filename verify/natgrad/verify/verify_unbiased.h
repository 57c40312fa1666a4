// The verdict on an episodic gradient estimator: is it unbiased for the exact ∇_θ J_N of its
// problem, to within the tolerance of the options (verdict.h)? For an LQ problem the estimator
// sees raw episodes (states, actions, costs) and the policy; for a finite MDP it sees episodes
// scored by MdpSampler (∇log π(a_t|s_t) per step and γ^t c_t). Batches of episodes are drawn
// with streams of the options' seed, so a report is replayed by its seed.
#ifndef NATGRAD_VERIFY_VERIFY_UNBIASED_H_
#define NATGRAD_VERIFY_VERIFY_UNBIASED_H_

#include <string>
#include <vector>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/model/finite_mdp.h"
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

// A finite MDP with a Gibbs policy, episodes of costs c_0 … c_N.
struct EpisodicMdpProblem {
  FiniteMdp mdp;
  GibbsPolicy policy;
  int horizon;
};

// Maps one batch of scored episodes to an estimate of ∇_θ J_N.
using ScoredGradientEstimator =
    std::function<Eigen::VectorXd(const std::vector<EpisodeScores>&)>;

// The target is EpisodicMdpReference's ∇J_N; the components are named theta[0], theta[1], ….
// @throws std::invalid_argument as VerifyMean, or for a horizon < 0.
[[nodiscard]] VerdictReport VerifyUnbiased(const ScoredGradientEstimator& estimator,
                                           const EpisodicMdpProblem& problem,
                                           const VerdictOptions& options);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_VERIFY_UNBIASED_H_
