#include "natgrad/dmp/gaussian_basis.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

GaussianBasis::GaussianBasis(Eigen::VectorXd centres, Eigen::VectorXd widths)
    : centres_(std::move(centres)), widths_(std::move(widths)) {
  if (centres_.size() == 0 || centres_.size() != widths_.size()) {
    throw std::invalid_argument("a Gaussian basis needs as many widths as centres (> 0), got " +
                                std::to_string(centres_.size()) + " centres and " +
                                std::to_string(widths_.size()) + " widths");
  }
  for (Eigen::Index i = 0; i < centres_.size(); ++i) {
    if (!(centres_(i) > 0.0 && centres_(i) <= 1.0)) {
      throw std::invalid_argument("basis centre c_" + std::to_string(i) + " = " +
                                  FormatNumber(centres_(i)) + " is not in (0, 1]");
    }
    RequirePositive("basis width h_" + std::to_string(i), widths_(i));
  }
}

GaussianBasis GaussianBasis::EvenlyTimed(int count, double alpha_x, double overlap) {
  if (count < 2) {
    throw std::invalid_argument("an evenly timed basis needs >= 2 functions, got " +
                                std::to_string(count));
  }
  RequirePositive("canonical rate alpha_x", alpha_x);
  RequirePositive("basis overlap", overlap);
  Eigen::VectorXd c(count), h(count);
  for (int i = 0; i < count; ++i) c(i) = std::exp(-alpha_x * i / (count - 1.0));
  for (int i = 0; i + 1 < count; ++i) h(i) = overlap / ((c(i + 1) - c(i)) * (c(i + 1) - c(i)));
  h(count - 1) = h(count - 2);
  return GaussianBasis(c, h);
}

Eigen::VectorXd GaussianBasis::Features(double x) const {
  if (!(x > 0.0 && x <= 1.0)) {
    throw std::invalid_argument("canonical phase x = " + FormatNumber(x) + " is not in (0, 1]");
  }
  Eigen::VectorXd phi(size());
  Features(x, centres_, widths_.data(), phi.data());
  return phi;
}

}  // namespace natgrad
