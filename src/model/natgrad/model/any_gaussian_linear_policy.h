// Either form of the Gaussian linear policy u ~ N(Kx, Σ): natgrad's own (θ = [vec K; η], the
// paper's σ = σ_min + logistic(η)) or one in any parameterisation (ParameterisedGaussianPolicy).
// Samplers and references take either; natgrad's keeps its specialised formulas.
#ifndef NATGRAD_MODEL_ANY_GAUSSIAN_LINEAR_POLICY_H_
#define NATGRAD_MODEL_ANY_GAUSSIAN_LINEAR_POLICY_H_

#include <variant>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/parameterised_gaussian_policy.h"

namespace natgrad {

using AnyGaussianLinearPolicy = std::variant<GaussianLinearPolicy, ParameterisedGaussianPolicy>;

}  // namespace natgrad

#endif  // NATGRAD_MODEL_ANY_GAUSSIAN_LINEAR_POLICY_H_
