// Footnote 2 of the paper: how many samples each estimator needs on a small MDP before its
// estimate comes within 45° of the truth. On ThreeStateChain() with the uniformly random Gibbs
// policy, at each number of samples (transitions): REINFORCE, GPOMDP (optimal baselines) and
// eNAC on episodes of kFootnoteTwoEpisodeSteps steps against the episodic references
// (EpisodicMdpReference: ∇J_N, and eNAC's limit in its Fisher metric), and NAC's LSTD-Q(0.5)
// critic on one continuing stream of the same number of transitions against (1 − γ)F⁻¹∇J
// (FiniteMdpReference, in F's metric). Repetition stream s draws the episodes and then the
// critic's stream from one engine, RandomStream(seed, s).
#ifndef NATGRAD_EXPERIMENTS_FOOTNOTE_TWO_H_
#define NATGRAD_EXPERIMENTS_FOOTNOTE_TWO_H_

#include <cstdint>
#include <vector>

#include "natgrad/experiments/angle_sweep.h"

namespace natgrad {

inline constexpr int kFootnoteTwoEpisodeSteps = 50;

// Estimators "reinforce", "gpomdp", "enac", "nac"; sizes are transitions, a multiple of the
// episode length for the episodic estimators (the remainder is not used).
// @throws std::invalid_argument as SweepAngles, or if a size is below one episode.
AngleSweep FootnoteTwoAngles(std::vector<int> samples, int repetitions, std::uint64_t seed);

}  // namespace natgrad

#endif  // NATGRAD_EXPERIMENTS_FOOTNOTE_TWO_H_
