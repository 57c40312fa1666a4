#include "natgrad/learners/angle_window.h"

#include <algorithm>
#include <stdexcept>

namespace natgrad {

AngleWindow::AngleWindow(int window, double epsilon) : epsilon_(epsilon) {
  if (window < 0 || !(epsilon > 0.0)) {
    throw std::invalid_argument("angle test needs window h >= 0 and epsilon > 0");
  }
  history_.resize(static_cast<std::size_t>(window) + 1);
}

bool AngleWindow::Converged(const Eigen::VectorXd& w) {
  const bool converged =
      count_ == history_.size() &&
      std::all_of(history_.begin(), history_.end(),
                  [&](const Eigen::VectorXd& old) { return Angle(w, old) <= epsilon_; });
  history_[next_] = w;
  next_ = (next_ + 1) % history_.size();
  count_ = std::min(count_ + 1, history_.size());
  return converged;
}

}  // namespace natgrad
