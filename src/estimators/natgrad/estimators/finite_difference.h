// The finite-difference policy-gradient estimator (as in Peters' policy-gradient toolbox):
// M random perturbations δθ_i ~ N(0, s²I); for each, one episode at θ + δθ_i and one at
// θ − δθ_i from the same random stream (common random numbers), ΔR_i = R(θ + δθ_i) −
// R(θ − δθ_i); then ∇J_N ≈ argmin_g Σ_i (δθ_iᵀg − ΔR_i/2)² (RegularisedSolve).
// Central differences cancel the even terms: the bias is O(s²) (J_N is smooth in θ).
#ifndef NATGRAD_ESTIMATORS_FINITE_DIFFERENCE_H_
#define NATGRAD_ESTIMATORS_FINITE_DIFFERENCE_H_

#include "natgrad/estimators/gradient_estimate.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {

struct FiniteDifferenceOptions {
  int perturbations = 40;  // M ≥ number of parameters
  double step = 0.05;      // s, in θ's units
  int horizon = 100;       // N: episodes have costs c_0 … c_N

  // @throws std::invalid_argument naming the field: M ≥ 1, s finite and > 0, N ≥ 0.
  void Validate() const;
};

// ∇_θ J_N. @throws std::invalid_argument as FiniteDifferenceOptions::Validate, or if
//   M < ParameterCount().
GradientEstimate EstimateFiniteDifference(const LinearQuadraticSystem& system,
                                          const GaussianLinearPolicy& policy,
                                          const FiniteDifferenceOptions& options,
                                          RandomEngine& engine);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_FINITE_DIFFERENCE_H_
