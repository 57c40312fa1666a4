// Table 1 step 5's convergence test: the last h + 1 critic solutions w_{t−τ}, τ ∈ [0, h], all
// within angle ε of the newest w_{t+1}.
#ifndef NATGRAD_LEARNERS_ANGLE_WINDOW_H_
#define NATGRAD_LEARNERS_ANGLE_WINDOW_H_

#include <deque>

#include <Eigen/Core>

#include "natgrad/math/angles.h"

namespace natgrad {

class AngleWindow {
 public:
  // @throws std::invalid_argument if h < 0 or ε ≤ 0.
  AngleWindow(int window, double epsilon);

  // Adds w_{t+1}; true if the h + 1 solutions before it are all within ε of it.
  bool Converged(const Eigen::VectorXd& w);
  void Clear() { history_.clear(); }

 private:
  std::size_t window_;
  double epsilon_;
  std::deque<Eigen::VectorXd> history_;
};

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_ANGLE_WINDOW_H_
