#include "natgrad/estimators/gpomdp_stream.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

GpomdpStream::GpomdpStream(Eigen::Index parameter_count, double beta) : beta_(beta) {
  if (parameter_count < 1) {
    throw std::invalid_argument("GPOMDP needs at least one policy parameter, got " +
                                std::to_string(parameter_count));
  }
  if (!(beta >= 0.0 && beta < 1.0)) {
    throw std::invalid_argument("GPOMDP's eligibility discount beta must lie in [0, 1), got " +
                                FormatNumber(beta));
  }
  trace_ = sum_ = Eigen::VectorXd::Zero(parameter_count);
}

void GpomdpStream::Update(const Eigen::VectorXd& score, double cost) {
  RequireShape("GPOMDP score", score, trace_.size(), 1);
  RequireFinite("GPOMDP score", score);
  if (!std::isfinite(cost)) {
    throw std::invalid_argument("GPOMDP cost must be finite, got " + FormatNumber(cost));
  }
  trace_ = beta_ * trace_ + score;
  sum_ += cost * trace_;
  ++steps_;
}

Eigen::VectorXd GpomdpStream::Gradient() const {
  if (steps_ == 0) throw std::invalid_argument("GPOMDP has no steps to average");
  return sum_ / static_cast<double>(steps_);
}

}  // namespace natgrad
