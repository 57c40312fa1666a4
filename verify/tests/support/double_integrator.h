// The verdict tests' problem and estimator: a double integrator on which REINFORCE needs about
// 10⁵ episodes for a verdict at δ = 10 %, and REINFORCE written by hand with three realistic
// bugs as switches.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_DOUBLE_INTEGRATOR_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_DOUBLE_INTEGRATOR_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/verify/problem.h"

namespace natgrad::testing {

// Provenance: x' = Ax + Bu + w with a 0.1 s step, Q = I, R = 0.1, μ_0 = (1, 0), Σ_0 = 0.001·I,
// Σ_T = 0.01·I, γ = 0.9, gain K = (−1, −0.5), η = −2 (σ = 0.98), N = 5.
inline LinearQuadraticSystem DoubleIntegratorSystem(double gamma = 0.9) {
  Eigen::Matrix2d A;
  A << 1, 0.1, 0, 1;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  return LinearQuadraticSystem(A, Eigen::Vector2d(0, 0.1), I, Eigen::MatrixXd::Constant(1, 1, 0.1),
                               0.001 * I, 0.01 * I, Eigen::Vector2d(1, 0), gamma);
}

inline GaussianLinearPolicy DoubleIntegratorPolicy() {
  return GaussianLinearPolicy(Eigen::RowVector2d(-1, -0.5), Eigen::VectorXd::Constant(1, -2.0),
                              0.1);
}

inline verify::Problem DoubleIntegrator() {
  return verify::Problem::FiniteHorizonLq(DoubleIntegratorSystem(), DoubleIntegratorPolicy(), 5);
}

// REINFORCE by hand with the leave-one-out mean return as baseline, the three bugs as switches.
struct HandReinforce {
  bool discount = true;           // bug 1 when false: the return Σ_t c_t
  bool same_sample_mean = false;  // bug 2: the batch's mean return, own episode included
  bool score_to_last = true;      // bug 3 when false: the score summed only to t = N − 1
  Eigen::VectorXd operator()(const verify::EpisodeBatch& batch) const {
    const std::vector<Episode>& episodes = batch.episodes;
    const GaussianLinearPolicy& policy = *batch.policy;
    const std::size_t M = episodes.size();
    std::vector<Eigen::VectorXd> psi(M);
    Eigen::VectorXd returns(static_cast<Eigen::Index>(M));
    for (std::size_t e = 0; e < M; ++e) {
      const Episode& episode = episodes[e];
      const std::size_t T = episode.costs.size();
      psi[e] = Eigen::VectorXd::Zero(policy.ParameterCount());
      double R = 0.0, weight = 1.0;
      for (std::size_t t = 0; t < T; ++t, weight *= discount ? batch.gamma : 1.0) {
        if (score_to_last || t + 1 < T)
          psi[e] += policy.Score(episode.states[t], episode.actions[t]);
        R += weight * episode.costs[t];
      }
      returns(static_cast<Eigen::Index>(e)) = R;
    }
    const double total = returns.sum(), m = static_cast<double>(M);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(policy.ParameterCount());
    for (std::size_t e = 0; e < M; ++e) {
      const double R = returns(static_cast<Eigen::Index>(e));
      const double baseline = same_sample_mean ? total / m : (total - R) / (m - 1.0);
      g += psi[e] * (R - baseline);
    }
    return g / m;
  }
};

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_DOUBLE_INTEGRATOR_H_
