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
#ifndef NATGRAD_APP_EXPERIMENTS_ESTIMATOR_QUALITY_H_
#define NATGRAD_APP_EXPERIMENTS_ESTIMATOR_QUALITY_H_

#include <cstdint>
#include <vector>

#include "app/experiments/angle_sweep.h"

namespace natgrad::app {

// Estimators "reinforce", "gpomdp", "enac"; sizes are episodes per batch.
// @throws std::invalid_argument as SweepAngles.
AngleSweep CartPoleEstimatorQuality(std::vector<int> episodes, int repetitions, std::uint64_t seed);
AngleSweep ReachingEstimatorQuality(std::vector<int> episodes, int repetitions, std::uint64_t seed);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_ESTIMATOR_QUALITY_H_
