// Estimator quality: the angle between each episodic estimator's estimate and what it
// estimates, against the number of episodes, on two problems with closed-form targets:
//   the cart-pole (centre policy, γ = 0.99, 1 s episodes): REINFORCE and GPOMDP (optimal
//     baselines) against ∇J_N, eNAC against its limit FiniteHorizonLqReference::
//     EpisodicNacLimit (the natural gradient's finite-horizon form);
//   the reaching task of one DOF (docs/dmp.md, at w = w*/2): REINFORCE and GPOMDP against
//     ∇J, eNAC against F⁻¹∇J (OpenLoopLqReference).
// eNAC's angle is measured in the Fisher metric (the reference's summed F), the vanilla
// estimators' in the Euclidean one. All three see the same batch; episode e of repetition
// stream s draws from stream s·10⁶ + e (a block of 10⁶ streams per repetition).
#ifndef NATGRAD_EXPERIMENTS_ESTIMATOR_QUALITY_H_
#define NATGRAD_EXPERIMENTS_ESTIMATOR_QUALITY_H_

#include <cstdint>
#include <vector>

#include "natgrad/experiments/angle_sweep.h"

namespace natgrad {

// Estimators "reinforce", "gpomdp", "enac"; sizes are episodes per batch.
// @throws std::invalid_argument as SweepAngles.
AngleSweep CartPoleEstimatorQuality(std::vector<int> episodes, int repetitions, std::uint64_t seed);
AngleSweep ReachingEstimatorQuality(std::vector<int> episodes, int repetitions, std::uint64_t seed);

}  // namespace natgrad

#endif  // NATGRAD_EXPERIMENTS_ESTIMATOR_QUALITY_H_
