#include "natgrad/verify/random_lq_problem.h"

#include <cmath>
#include <stdexcept>

#include "natgrad/math/option_checks.h"
#include "natgrad/math/stein_equation.h"

namespace natgrad::verify {
namespace {

Eigen::MatrixXd RandomMatrix(Eigen::Index rows, Eigen::Index cols, RandomEngine& engine) {
  return StandardNormalVector(rows * cols, engine).reshaped(rows, cols);
}

}  // namespace

Eigen::MatrixXd RandomSpd(Eigen::Index n, RandomEngine& engine) {
  const Eigen::MatrixXd L = RandomMatrix(n, n, engine) / std::sqrt(static_cast<double>(n));
  return L * L.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
}

void RandomLqOptions::Validate() const {
  RequireOptionAtLeast("state_dim", state_dim, 1);
  RequireOptionAtLeast("action_dim", action_dim, 1);
  RequireOptionIn("gamma", gamma, 0.0, 1.0, Bounds::kOpen);
  RequireOptionIn("discounted_radius", discounted_radius, 0.0, 1.0, Bounds::kOpen);
  RequireOptionPositive("sigma_min", sigma_min);
}

RandomLqProblem DrawRandomLqProblem(const RandomLqOptions& o, RandomEngine& engine) {
  o.Validate();
  const Eigen::Index n = o.state_dim, m = o.action_dim;
  const Eigen::MatrixXd B = RandomMatrix(n, m, engine);
  const Eigen::MatrixXd K = RandomMatrix(m, n, engine) / std::sqrt(static_cast<double>(n));
  // Draw the closed loop, scale it to the wanted radius, and set A = A_K − BK.
  Eigen::MatrixXd closed_loop = RandomMatrix(n, n, engine);
  closed_loop *= o.discounted_radius / (std::sqrt(o.gamma) * SpectralRadius(closed_loop));
  const Eigen::VectorXd mu0 = StandardNormalVector(n, engine);
  const Eigen::VectorXd eta = StandardNormalVector(m, engine);
  LinearQuadraticSystem system(closed_loop - B * K, B, RandomSpd(n, engine), RandomSpd(m, engine),
                               RandomSpd(n, engine), 0.1 * RandomSpd(n, engine), mu0, o.gamma);
  return {std::move(system), GaussianLinearPolicy(K, eta, o.sigma_min)};
}

}  // namespace natgrad::verify
