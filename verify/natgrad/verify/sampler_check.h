// The sampler check: are a user's episodes those of the model? A simulator with a wrong noise
// level, a cost reported one step late or a wrong start distribution gives estimators biased
// targets that no estimator check can see; this check sees them. Per checked step t it tests
// the episodes' means of
//
//   x_t (n entries),   x_t x_tᵀ (its upper triangle),   c_t (undiscounted)
//
// against the closed loop's exact moments (reference/lq_step_moments.h) with VerifyMean: each
// entry must agree to within δ of its own scale — √(X_t,ii) for E[x_t,i] (δ of the state's root
// mean square), √(X_t,ii X_t,jj) ≥ |X_t,ij| for E[x_t,i x_t,j], E[c_t] for E[c_t] — with the
// verdict's α and β (pass: every checked moment within δ with confidence 1 − β; fail: some
// moment off at the false-failure rate α; inconclusive: the sample could not tell). What it
// can detect: a difference in the first two moments of the states or in the mean cost at a
// checked step; not one in higher moments (a non-Gaussian noise of the right covariance).
//
// On a finite MDP (VerifyMdpSampler) it tests per checked step the frequencies of the states
// and the mean cost,
//
//   Pr(s_t = s) for the kMostStatesPerStep likeliest states but the likeliest (1 − the sum of
//   the rest, a relation), Pr(s_t among the unlisted others),   E[c_t]
//
// against the exact step distributions (reference/mdp_step_distributions.h), a frequency to
// within δ·max(p, 1/S) of its probability p, the mean cost to within δ of the cost's root mean
// square √E[c_t²]. A frequency is listed only where its probability p (the others' too) lies
// in [q, 1 − q], q = 20/(pilot batches × the smallest batch size), so that the pilot sees it
// vary. What it can detect: a shift of probability between the listed states (or to the
// others) or in the mean cost at a checked step — a wrong transition, start distribution or
// policy, a cost reported a step late; not a change within the others, nor at a step whose
// states are all but certain (a fixed start: the later steps see a wrong one).
#ifndef NATGRAD_VERIFY_SAMPLER_CHECK_H_
#define NATGRAD_VERIFY_SAMPLER_CHECK_H_

#include <functional>
#include <vector>

#include "natgrad/model/any_gaussian_linear_policy.h"
#include "natgrad/model/finite_mdp.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

// The user's sampler: `episodes` episodes of the policy on the system, of N + 1 costs and at
// least N + 1 states each (actions are not read), drawn from randomness of `first` alone (so
// a verdict replays). Episode k may use the stream first.Offset(k), as natgrad's own do.
using EpisodeDraw = std::function<std::vector<Episode>(RandomSeed first, int episodes)>;

// The steps checked by default: all of 0 … N if their moments number at most
// kMostCheckedEntries, else 0, 1, 2, 4, 8, … and N, as many as fit (at least 0 and N).
inline constexpr int kMostCheckedEntries = 128;
[[nodiscard]] std::vector<int> DefaultCheckedSteps(int horizon, Eigen::Index state_dim);

// The verdict on the user's episodes. `steps` empty: DefaultCheckedSteps. Batch sizes empty:
// {10} (a batch's moments are plain means: one size sees every bias). The report's labels
// name each moment ("E[x_3[1]]", "E[x_3[0] x_3[1]]", "E[c_3]"); absolute_tolerance in options
// is replaced by δ times the scales above.
// @throws std::invalid_argument for a step outside [0, N] or repeated, an episode with fewer
//   than N + 1 costs or states or a state of the wrong size (naming the batch, the episode and
//   the rule), the policy not fitting the system, or as VerifyMean.
[[nodiscard]] VerdictReport VerifyLqSampler(const EpisodeDraw& draw,
                                            const LinearQuadraticSystem& system,
                                            const AnyGaussianLinearPolicy& policy, int horizon,
                                            const VerdictOptions& options,
                                            std::vector<int> steps = {});

// The states listed a step (the rest are one entry), and the default steps of a finite MDP:
// as DefaultCheckedSteps, for its entries a step.
inline constexpr Eigen::Index kMostStatesPerStep = 15;
[[nodiscard]] std::vector<int> DefaultMdpCheckedSteps(int horizon, Eigen::Index states);

// The verdict on the user's episodes of `policy` on `mdp`: each state s_t an index as a
// 1-vector (natgrad's own MDP episodes), N + 1 costs c_t — or, for an episode that reached a
// terminal state s_T first, T costs and the states s_0 … s_T (it counts as staying at s_T at no
// cost). Labels "Pr[s_3 = 7]", "Pr[s_3 other]", "E[c_3]"; otherwise as VerifyLqSampler.
// @throws std::invalid_argument for a step outside [0, N] or repeated, an episode with fewer
//   than N + 1 costs or states that does not end at a terminal state, a state that is not an
//   index in [0, S) (naming the batch, the episode and the rule), the policy not fitting the
//   MDP, or as VerifyMean.
[[nodiscard]] VerdictReport VerifyMdpSampler(const EpisodeDraw& draw, const FiniteMdp& mdp,
                                             const MdpPolicy& policy, int horizon,
                                             const VerdictOptions& options,
                                             std::vector<int> steps = {});

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_SAMPLER_CHECK_H_
