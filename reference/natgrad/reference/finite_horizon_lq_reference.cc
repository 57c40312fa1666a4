#include "natgrad/reference/finite_horizon_lq_reference.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "natgrad/math/interruption.h"

namespace natgrad::reference {

FiniteHorizonLqReference::FiniteHorizonLqReference(const LinearQuadraticSystem& system,
                                                   LqPolicyCoordinates policy, int horizon,
                                                   double moment_memory)
    : policy_(std::move(policy)), horizon_(horizon) {
  if (horizon < 0 || horizon > kMostHorizon) {
    throw std::invalid_argument("horizon N must lie in [0, 10000000], got " +
                                std::to_string(horizon));
  }
  const ClosedLoop loop = policy_.Loop(system);
  const double g = system.gamma();
  const Eigen::Index n = system.state_dim();

  // The backward pass below needs X_t in reverse order. Keeping all N + 1 of them takes
  // (N+1)·n² numbers: fine up to `moment_memory` bytes, but 29 GB for N = 10⁶, n = 60. Beyond
  // that the forward pass keeps every L-th, L = ⌈√(N+1)⌉, and each segment's X_t are
  // recomputed from its checkpoint just before the backward pass reaches it: O(√N·n²) memory
  // for one more forward pass, the same bits.
  const double stored_bytes = (horizon + 1.0) * static_cast<double>(n * n) * sizeof(double);
  const int segment = stored_bytes <= moment_memory
                          ? horizon + 1
                          : static_cast<int>(std::ceil(std::sqrt(horizon + 1.0)));
  std::vector<Eigen::MatrixXd> checkpoints;
  Eigen::MatrixXd forward = loop.initial_moment;
  for (int t = 0; t <= horizon / segment * segment; ++t) {  // up to the last checkpoint
    PollInterruption();
    if (t % segment == 0) checkpoints.push_back(forward);
    forward = loop.NextMoment(forward);
  }
  std::vector<Eigen::MatrixXd> X(static_cast<std::size_t>(segment));  // one segment's X_t
  int segment_first = -1;
  const auto moment = [&](int t) -> const Eigen::MatrixXd& {
    const int first = t / segment * segment;
    if (first != segment_first) {
      segment_first = first;
      X[0] = checkpoints[static_cast<std::size_t>(first / segment)];
      for (int k = 1; k < segment && first + k <= horizon; ++k) X[k] = loop.NextMoment(X[k - 1]);
    }
    return X[static_cast<std::size_t>(t - first)];
  };

  // Backward: P_t and c_t from P_{N+1} = 0, c_{N+1} = 0, accumulating the γ^t-weighted
  // sensitivities of step t with P_{t+1} on the way.
  std::vector<double> discount(static_cast<std::size_t>(horizon) + 1, 1.0);
  for (int t = 1; t <= horizon; ++t) discount[t] = discount[t - 1] * g;

  Eigen::MatrixXd P_next = Eigen::MatrixXd::Zero(n, n);
  double c_next = 0.0;
  const Eigen::Index m = system.action_dim();
  Eigen::MatrixXd dJ_dK = Eigen::MatrixXd::Zero(m, n), episodic_dK = dJ_dK;
  Eigen::MatrixXd dJ_dSigma = Eigen::MatrixXd::Zero(m, m), episodic_dSigma = dJ_dSigma;
  summed_moment_ = episodic_moment_ = Eigen::MatrixXd::Zero(n, n);
  J_ = 0.0;
  for (int t = horizon; t >= 0; --t) {
    PollInterruption();
    const Eigen::MatrixXd& X_t = moment(t);
    // ∂_t J / γ^t: the sensitivity of step t's action through the cost-to-go from t.
    const Eigen::MatrixXd step_dK = GainSensitivity(system, policy_.K(), loop, P_next) * X_t;
    const Eigen::MatrixXd step_dSigma = ExplorationSensitivity(system, P_next);
    const double episodic = discount[t] * discount[t];
    dJ_dK += discount[t] * step_dK;
    dJ_dSigma += discount[t] * step_dSigma;
    episodic_dK += episodic * step_dK;
    episodic_dSigma += episodic * step_dSigma;
    summed_moment_ += X_t;
    episodic_moment_ += episodic * X_t;
    episodic_weight_ += episodic;
    J_ += discount[t] * loop.ExpectedCost(X_t);
    const double c = loop.exploration_cost + g * (P_next.cwiseProduct(loop.W).sum() + c_next);
    P_next = loop.CostToGo(P_next, g);
    c_next = c;
  }
  P0_ = P_next;
  c0_ = c_next;
  gradient_ = policy_.Gradient(dJ_dK, dJ_dSigma);
  episodic_gradient_ = policy_.Gradient(episodic_dK, episodic_dSigma);
  fisher_ = policy_.Fisher(summed_moment_, horizon + 1.0);
}

Eigen::VectorXd FiniteHorizonLqReference::NaturalGradient() const {
  return policy_.SolveFisher(summed_moment_, horizon_ + 1.0, gradient_);
}

Eigen::MatrixXd FiniteHorizonLqReference::EpisodicNacFisher() const {
  return policy_.Fisher(episodic_moment_, episodic_weight_);
}

Eigen::VectorXd FiniteHorizonLqReference::EpisodicNacLimit() const {
  return policy_.SolveFisher(episodic_moment_, episodic_weight_, episodic_gradient_);
}

}  // namespace natgrad::reference
