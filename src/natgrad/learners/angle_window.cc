#include "natgrad/learners/angle_window.h"

#include <algorithm>
#include <stdexcept>

namespace natgrad {

AngleWindow::AngleWindow(int window, double epsilon)
    : window_(static_cast<std::size_t>(window)), epsilon_(epsilon) {
  if (window < 0 || !(epsilon > 0.0)) {
    throw std::invalid_argument("angle test needs window h >= 0 and epsilon > 0");
  }
}

bool AngleWindow::Converged(const Eigen::VectorXd& w) {
  const bool full = history_.size() == window_ + 1;
  const bool converged =
      full && std::all_of(history_.begin(), history_.end(),
                          [&](const Eigen::VectorXd& old) { return Angle(w, old) <= epsilon_; });
  history_.push_back(w);
  if (history_.size() > window_ + 1) history_.pop_front();
  return converged;
}

}  // namespace natgrad
