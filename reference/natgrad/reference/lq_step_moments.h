// The exact moments of each step of an LQ system under a Gaussian linear policy (either form):
// with u_t = Kx_t + Lε_t, x_{t+1} = Ax_t + Bu_t + w_t = A_K x_t + BLε_t + w_t,
//
//   E[x_0] = μ_0,  E[x_{t+1}] = A_K E[x_t];   X_0 = Σ_0 + μ_0μ_0ᵀ,  X_{t+1} = A_K X_t A_Kᵀ + W;
//   E[c_t] = tr((Q + KᵀRK) X_t) + tr(RΣ)                       (docs/derivations.md)
//
// what a sampler of the model must reproduce step by step (the sampler check,
// natgrad/verify/sampler_check.h). Σ_t γ^t E[c_t] is FiniteHorizonLqReference's J_N.
#ifndef NATGRAD_REFERENCE_LQ_STEP_MOMENTS_H_
#define NATGRAD_REFERENCE_LQ_STEP_MOMENTS_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/reference/lq_quantities.h"

namespace natgrad::reference {

struct StepMoments {
  Eigen::VectorXd mean;           // E[x_t]
  Eigen::MatrixXd second_moment;  // E[x_t x_tᵀ]
  double expected_cost = 0.0;     // E[c_t], undiscounted
};

// Steps t = 0 … N. @throws std::invalid_argument if N is outside [0, kMostHorizon] of
//   FiniteHorizonLqReference or the policy does not fit the system.
std::vector<StepMoments> LqStepMoments(const LinearQuadraticSystem& system,
                                       const LqPolicyCoordinates& policy, int horizon);

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_LQ_STEP_MOMENTS_H_
