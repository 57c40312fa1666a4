// Episodes of a Gaussian linear policy on an LQ system, without resets (the closed forms of
// reference/ assume none): x_0 ~ p(x_0) or fixed, u_t ~ π(·|x_t), x_{t+1} = Ax_t + Bu_t + w_t.
// Either form of the policy draws u_t = Kx_t + Lε_t from the same m standard normals ε_t
// (L = diag(σ) for natgrad's own), so both give the same episodes of the same π.
#ifndef NATGRAD_ROLLOUT_EPISODE_H_
#define NATGRAD_ROLLOUT_EPISODE_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/any_gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/gaussian_vector.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {

struct Episode {
  std::vector<Eigen::VectorXd> states;   // x_0 … x_{N+1}
  std::vector<Eigen::VectorXd> actions;  // u_0 … u_N
  std::vector<double> costs;             // c_0 … c_N

  // Σ_{t=0}^{N} γ^t c_t.
  double DiscountedCost(double gamma) const;
};

class EpisodeSampler {
 public:
  // @throws std::invalid_argument if the policy's dimensions differ from the system's.
  EpisodeSampler(const LinearQuadraticSystem& system, AnyGaussianLinearPolicy policy);

  // An episode with costs c_0 … c_N from x_0 ~ N(μ_0, Σ_0).
  // @throws std::invalid_argument if N < 0.
  Episode Sample(int horizon, RandomEngine& engine) const;
  // The same from a fixed start state x_0. @throws std::invalid_argument if N < 0 or x_0 has
  //   the wrong size.
  Episode SampleFrom(const Eigen::VectorXd& x0, int horizon, RandomEngine& engine) const;

 private:
  LinearQuadraticSystem system_;
  AnyGaussianLinearPolicy policy_;
  GaussianVector start_, transition_noise_;
};

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_EPISODE_H_
