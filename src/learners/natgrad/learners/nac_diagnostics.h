// Why NAC does or does not reach the optimum on a noisy system (docs/learners.md): how far its
// LSTD-Q(λ) critic is from the exact compatible weights, and how far its actor steps are from
// the true natural descent direction. Both angles are measured in the Fisher metric F(θ) of
// eq. 18, in which the natural gradient is the steepest direction, with F and the exact
// direction from DiscountedLqReference.
#ifndef NATGRAD_LEARNERS_NAC_DIAGNOSTICS_H_
#define NATGRAD_LEARNERS_NAC_DIAGNOSTICS_H_

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "natgrad/learners/trace.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/rollout/transition_stream.h"

namespace natgrad {

// The actor frozen at `policy`: the critic of Table 1 (quadratic basis, trace cleared at
// resets, no forgetting) takes the stream's transitions; its w after checkpoints[i]
// transitions, empty while its A is still singular.
// @throws std::invalid_argument if the checkpoints are not positive and increasing, or
//   λ ∉ [0, 1].
std::vector<std::optional<Eigen::VectorXd>> FrozenCriticWeights(
    const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
    TransitionStream::Region inside, double lambda, const std::vector<long long>& checkpoints,
    RandomSeed seed);

// The angles (radians) between those w and (1 − γ)F⁻¹∇J in the Fisher metric.
// @throws std::invalid_argument if J(θ) does not exist, or as FrozenCriticWeights.
std::vector<std::optional<double>> FrozenCriticAngles(const LinearQuadraticSystem& system,
                                                      const GaussianLinearPolicy& policy,
                                                      TransitionStream::Region inside,
                                                      double lambda,
                                                      const std::vector<long long>& checkpoints,
                                                      RandomSeed seed);

// For each update k of a learner's trace whose J(θ_k) exists, its gain step ΔK = K_{k+1} − K_k
// against the exact natural descent −F⁻¹∇J(θ_k), both in the gain block F_KK of F(θ_k) (η is
// left out: its step is clipped by the η guard of step_rule.h): the angle between them
// (radians) and the step's length √(ΔKᵀF_KKΔK). A step of 0 is skipped. `sigma_min` is the
// policy's σ floor (θ = [vec K; η]).
struct NaturalStepComparison {
  double angle, fisher_length;
};
std::vector<NaturalStepComparison> CompareWithNaturalSteps(const LinearQuadraticSystem& system,
                                                           const Trace& trace, double sigma_min);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_NAC_DIAGNOSTICS_H_
