#include "natgrad/verify/richardson_gradient.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "natgrad/math/option_checks.h"

namespace natgrad::verify {

void RichardsonOptions::Validate() const {
  RequireOptionPositive("relative_step", relative_step);
  RequireOptionAtLeast("levels", levels, 2);
}

RichardsonGradient RichardsonDifferentiate(const std::function<double(const Eigen::VectorXd&)>& f,
                                           const Eigen::VectorXd& x,
                                           const RichardsonOptions& options) {
  options.Validate();
  RichardsonGradient result{Eigen::VectorXd(x.size()), Eigen::VectorXd(x.size())};
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    // T[k][j]: central difference at step h/2^k extrapolated j times.
    std::vector<std::vector<double>> T(options.levels);
    double h = options.relative_step * std::max(1.0, std::abs(x(i)));
    double best = 0.0, best_error = std::numeric_limits<double>::infinity();
    for (int k = 0; k < options.levels; ++k, h /= 2.0) {
      Eigen::VectorXd plus = x, minus = x;
      plus(i) += h;
      minus(i) -= h;
      T[k].push_back((f(plus) - f(minus)) / (2.0 * h));
      double factor = 4.0;
      for (int j = 1; j <= k; ++j, factor *= 4.0) {
        T[k].push_back(T[k][j - 1] + (T[k][j - 1] - T[k - 1][j - 1]) / (factor - 1.0));
        const double error =
            std::max(std::abs(T[k][j] - T[k][j - 1]), std::abs(T[k][j] - T[k - 1][j - 1]));
        if (error < best_error) {
          best_error = error;
          best = T[k][j];
        }
      }
    }
    result.gradient(i) = best;
    result.error_estimate(i) = best_error;
  }
  return result;
}

}  // namespace natgrad::verify
