// Footnote 2 of the paper: on the three-state, two-action MDP of Baxter, Bartlett & Weaver
// (model/baxter_three_state.h) "approximately 1000 samples" gave a policy-gradient estimate
// within 45° of the true gradient at the discount 0.95, and "Gullapalli's estimator would have
// achieved this in less than 20 samples". Measured here at the uniform policy θ = 0, under the
// average criterion of that work:
//
//   exact:     ∠(∇_βη, ∇η) for each β: the angle GPOMDP converges to (its bias), by
//              AverageCostMdpReference; β = 0 is immediate credit, Gullapalli's assumption
//              ∇d^π ≈ 0 (the paper's section 2.2);
//   sampled:   per number of transitions, the median over repetitions of ∠(Δ_T, ∇η) for GPOMDP
//              on one stream (gpomdp_stream.h, the reward of the state arrived at), every β
//              on the same stream, and of NAC's LSTD-Q(0.5) critic (tabular value features,
//              γ = 0.95, the same rewards) on the same stream against its exact target
//              (1 − γ)F⁻¹∇J (FiniteMdpReference at γ = 0.95), in F's metric; a critic that has
//              not yet solved its system has w = 0, which math/angles.h puts at 90°.
//
// Repetition stream s draws its stream from RandomStream(seed, s).
#ifndef NATGRAD_APP_EXPERIMENTS_FOOTNOTE_TWO_H_
#define NATGRAD_APP_EXPERIMENTS_FOOTNOTE_TWO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "app/experiments/angle_sweep.h"

namespace natgrad::app {

struct FootnoteTwo {
  std::vector<double> betas;
  std::vector<double> exact_degrees;  // ∠(∇_βη, ∇η) per β
  // Estimators GpomdpName(β) for each β, in order, then "nac"; sizes are transitions.
  AngleSweep sweep;
};

// "gpomdp_beta_0.95".
std::string GpomdpName(double beta);

// @throws std::invalid_argument as SweepAngles, or for a β ∉ [0, 1).
FootnoteTwo RunFootnoteTwo(std::vector<double> betas, std::vector<int> samples, int repetitions,
                           std::uint64_t seed);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_FOOTNOTE_TWO_H_
