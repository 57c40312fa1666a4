// The control variates of natgrad's own episodes (VerifyUnbiased, VerifyExpectation): statistics
// h of a batch whose means are known exactly, d entries a block, for ĝ − B(h − E h). Per episode,
// with scores s_t = ∇log π(u_t|x_t), cumulative scores S_{≤t} = Σ_{k≤t} s_k, S = S_{≤N},
// discounted costs g_t = γ^t c_t, return R = Σ_t g_t, and (where the problem has them) the
// exact discounted advantages a_t = γ^t A_t(x_t, u_t):
//
//   value        Σ_t g_t S_{≤t} − Σ_t a_t s_t   mean 0: both terms have mean ∇J_N (GPOMDP;
//                                                the policy gradient theorem)
//   past costs   R·S − Σ_t g_t S_{≤t}            = Σ_t s_t Σ_{k<t} g_k, mean 0 (s_t has mean 0
//                                                given the past)
//   score sums   S                               mean 0
// and per batch of M ≥ 2 episodes (zero at M = 1, where the fit leaves them out):
//   GPOMDP's and REINFORCE's baseline terms      natgrad's estimator without baseline less the
//                                                same with its leave-one-out optimal baseline:
//                                                mean 0, both exactly unbiased
//   cross returns  Σ_{i≠j} S_i R_j / M(M − 1)    mean 0: episodes i ≠ j are independent and
//   cross costs    Σ_{i≠j} Σ_t S_{i,≤t} g_{j,t} / M(M − 1)      E S_i = E S_{i,≤t} = 0
//
// Together they span every REINFORCE and GPOMDP with no, a constant, a per-time or a
// leave-one-out baseline up to Σ_t a_t s_t, whose spread is all that is left to test
// (docs/verification.md, "Control variates"). Without advantages (the reaching task) the set
// is natgrad's GPOMDP (mean ∇J_N) and the score sums.
#ifndef NATGRAD_VERIFY_EPISODE_CONTROLS_H_
#define NATGRAD_VERIFY_EPISODE_CONTROLS_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/verify/problem.h"
#include "natgrad/verify/verdict.h"

namespace natgrad::verify {

enum class EpisodeControl {
  kValue,
  kPastCosts,
  kScoreSums,
  kGpomdpBaseline,
  kReinforceBaseline,
  kCrossReturns,
  kCrossCosts,
  kGpomdp,
};

struct EpisodeControlSet {
  std::vector<EpisodeControl> blocks;  // in h's order
  ControlVariates variates;            // their names and means, d entries a block
};

// The blocks a problem offers, most useful first; none on a user's sampler's episodes (the
// means hold for the model's episodes only).
[[nodiscard]] std::vector<EpisodeControl> OfferedControls(const Problem& problem);

// The first blocks of `offered` whose fit a pilot of `pilot_batches` allows: 10 batches per
// control and one (B's d × c entries are fit on the pilot; a poorly fit B gives back what the
// controls remove).
[[nodiscard]] EpisodeControlSet FitControls(const Problem& problem,
                                            const std::vector<EpisodeControl>& offered,
                                            long long pilot_batches);
// The pilot batches that all of `offered` need.
[[nodiscard]] long long PilotForControls(const Problem& problem,
                                         const std::vector<EpisodeControl>& offered);

// h of one batch of the problem's episodes.
[[nodiscard]] Eigen::VectorXd ControlValues(const EpisodeBatch& batch, const Problem& problem,
                                            const std::vector<EpisodeControl>& blocks);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_EPISODE_CONTROLS_H_
