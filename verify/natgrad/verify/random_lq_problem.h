// Random LQ problems valid by construction, for tests and property tests: a closed loop with a
// chosen discounted spectral radius (spectral scaling, no rejection), SPD cost and noise
// matrices LLᵀ + εI, and a non-zero start mean μ_0.
#ifndef NATGRAD_VERIFY_RANDOM_LQ_PROBLEM_H_
#define NATGRAD_VERIFY_RANDOM_LQ_PROBLEM_H_

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad::verify {

struct RandomLqProblem {
  LinearQuadraticSystem system;
  GaussianLinearPolicy policy;
};

struct RandomLqOptions {
  Eigen::Index state_dim = 3;
  Eigen::Index action_dim = 1;
  double gamma = 0.9;
  double discounted_radius = 0.8;  // √γ·ρ(A + BK) of the drawn policy, in (0, 1)
  double sigma_min = 0.1;

  // @throws std::invalid_argument naming the field: dimensions ≥ 1, γ and discounted_radius
  //   in (0, 1), sigma_min finite and > 0.
  void Validate() const;
};

// A random symmetric positive definite n×n matrix LLᵀ + εI (ε = 0.1).
Eigen::MatrixXd RandomSpd(Eigen::Index n, RandomEngine& engine);

// @throws std::invalid_argument as RandomLqOptions::Validate.
RandomLqProblem DrawRandomLqProblem(const RandomLqOptions& options, RandomEngine& engine);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RANDOM_LQ_PROBLEM_H_
