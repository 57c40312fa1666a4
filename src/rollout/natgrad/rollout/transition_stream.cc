#include "natgrad/rollout/transition_stream.h"

#include <stdexcept>
#include <utility>

namespace natgrad {

TransitionStream::TransitionStream(const LinearQuadraticSystem& system, Region inside,
                                   RandomSeed seed)
    : system_(system),
      inside_(std::move(inside)),
      engine_(seed.Engine()),
      start_(system.mu0(), system.Sigma0()),
      transition_noise_(Eigen::VectorXd::Zero(system.state_dim()), system.SigmaT()),
      x_(start_.Draw(engine_)) {}

Transition TransitionStream::Next(const GaussianLinearPolicy& policy) {
  if (policy.state_dim() != system_.state_dim() || policy.action_dim() != system_.action_dim()) {
    throw std::invalid_argument("policy and system dimensions differ");
  }
  Transition t;
  t.x = x_;
  t.u = policy.Action(x_, StandardNormalVector(system_.action_dim(), engine_));
  t.cost = system_.Cost(t.x, t.u);
  t.x_next = system_.A() * t.x + system_.B() * t.u + transition_noise_.Draw(engine_);
  t.reset = inside_ && !inside_(t.x_next);
  x_ = t.reset ? start_.Draw(engine_) : t.x_next;
  ++steps_;
  resets_ += t.reset ? 1 : 0;
  return t;
}

}  // namespace natgrad
