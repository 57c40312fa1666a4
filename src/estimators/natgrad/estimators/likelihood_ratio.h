// The likelihood-ratio ('vanilla') estimators of ∇_θ J_N(θ), J_N = E[Σ_{t=0}^{N} γ^t c_t],
// from episodes of one policy (section 2.2):
//
//   episodic REINFORCE (Williams 1992):  ĝ = (1/M) Σ_e (Σ_t ∇log π_{e,t}) ⊙ (R_e − b),
//       R_e = Σ_t γ^t c_{e,t}, with b = 0 or the variance-minimising per-component baseline
//       b_k = E[ψ_k² R]/E[ψ_k²], ψ_e = Σ_t ∇log π_{e,t};
//   GPOMDP / policy-gradient theorem (eq. 12):  ĝ = (1/M) Σ_e Σ_t ψ_{e,t} ⊙ (γ^t c_{e,t} − b_t),
//       ψ_{e,t} = Σ_{τ≤t} ∇log π_{e,τ}, with b_t = 0 or b_{t,k} = E[ψ_{t,k}² γ^t c_t]/E[ψ_{t,k}²]
//       (Peters & Schaal 2008).
//
// The optimal baselines are estimated leave-one-out: episode e's baseline comes from the
// other M − 1 episodes, so it is independent of e and every estimate stays exactly unbiased
// (the plain same-sample estimate is biased by O(1/M): measured −17 % and −23 % on two
// components at M = 20 in verify/tests/estimators/likelihood_ratio_test.cc before this rule).
// kOptimal needs M ≥ 2.
#ifndef NATGRAD_ESTIMATORS_LIKELIHOOD_RATIO_H_
#define NATGRAD_ESTIMATORS_LIKELIHOOD_RATIO_H_

#include <vector>

#include "natgrad/estimators/gradient_estimate.h"
#include "natgrad/estimators/score_sums.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/rollout/episode.h"

namespace natgrad {

// b = 0, or the leave-one-out variance-minimising baseline above. (eNAC's baselines are
// regressors of its critic instead: EnacBaseline in episodic_nac.h.)
enum class Baseline { kNone, kOptimal };

// ∇_θ J_N by episodic REINFORCE. @throws std::invalid_argument as ScoreEpisodes, or for
//   kOptimal with fewer than 2 episodes.
GradientEstimate EstimateReinforce(const std::vector<Episode>& episodes,
                                   const GaussianLinearPolicy& policy, double gamma,
                                   Baseline baseline);

// ∇_θ J_N by GPOMDP. @throws std::invalid_argument as ScoreEpisodes.
GradientEstimate EstimateGpomdp(const std::vector<Episode>& episodes,
                                const GaussianLinearPolicy& policy, double gamma,
                                Baseline baseline);

// The same from episodes already scored, for any policy whose score the caller computes (the
// movement primitives of natgrad/dmp/ among them). Episodes may differ in length (a finite
// MDP's that reached a terminal state): past its end an episode counts as staying put at no cost
// with no further score, the absorbing chain of the same J. @throws std::invalid_argument if
// `scored` is empty, its episodes differ in parameter count, or as above.
GradientEstimate EstimateReinforce(const std::vector<EpisodeScores>& scored, Baseline baseline);
GradientEstimate EstimateGpomdp(const std::vector<EpisodeScores>& scored, Baseline baseline);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_LIKELIHOOD_RATIO_H_
