// Table 1 step 5's convergence test: the last h + 1 critic solutions w_{t−τ}, τ ∈ [0, h], all
// within angle ε of the newest w_{t+1}.
#ifndef NATGRAD_LEARNERS_ANGLE_WINDOW_H_
#define NATGRAD_LEARNERS_ANGLE_WINDOW_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/math/angles.h"

namespace natgrad {

class AngleWindow {
 public:
  // @throws std::invalid_argument if h < 0 or ε ≤ 0.
  AngleWindow(int window, double epsilon);

  // Adds w_{t+1}; true if the h + 1 solutions before it are all within ε of it.
  bool Converged(const Eigen::VectorXd& w);
  void Clear() { count_ = next_ = 0; }

 private:
  double epsilon_;
  std::vector<Eigen::VectorXd> history_;  // a ring of h + 1 solutions, storage reused
  std::size_t count_ = 0, next_ = 0;      // how many it holds; where the next one goes
};

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_ANGLE_WINDOW_H_
