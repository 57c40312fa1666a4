// A continuing stream of transitions (x_t, u_t, c_t, x_{t+1}) of an LQ system at its own time
// step (60 Hz for the cart-pole), with the paper's reset rule (section 4.1): when x_{t+1}
// leaves the acceptable region, the stream continues from a new start state x ~ p(x_0).
// The policy is passed at every step, so an actor may change it between steps.
#ifndef NATGRAD_ROLLOUT_TRANSITION_STREAM_H_
#define NATGRAD_ROLLOUT_TRANSITION_STREAM_H_

#include <functional>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/rollout/gaussian_vector.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad {

struct Transition {
  Eigen::VectorXd x, u;
  double cost;
  Eigen::VectorXd x_next;  // the state the dynamics reached, inside the region or not
  bool reset;              // x_next left the region: the next transition starts at a new x_0
};

class TransitionStream {
 public:
  using Region = std::function<bool(const Eigen::VectorXd&)>;

  // `inside` decides the acceptable region; a null function means no resets.
  // Every draw, the first state x_0 ~ p(x_0) among them, comes from `seed`'s stream.
  TransitionStream(const LinearQuadraticSystem& system, Region inside, RandomSeed seed);

  // @throws std::invalid_argument if the policy's dimensions differ from the system's.
  Transition Next(const GaussianLinearPolicy& policy);

  long long steps() const { return steps_; }
  long long resets() const { return resets_; }

 private:
  LinearQuadraticSystem system_;
  Region inside_;
  RandomEngine engine_;
  GaussianVector start_, transition_noise_;
  Eigen::VectorXd x_;
  long long steps_ = 0, resets_ = 0;
};

}  // namespace natgrad

#endif  // NATGRAD_ROLLOUT_TRANSITION_STREAM_H_
