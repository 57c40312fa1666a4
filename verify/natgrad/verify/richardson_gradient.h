// Reference gradients by Richardson-extrapolated central differences: the independent route
// against which natgrad checks every analytic gradient (in the spirit of Ceres'
// GradientChecker; point it at your own closed forms too).
//
// Per coordinate i, D(h) = (f(x + h e_i) − f(x − h e_i))/(2h) has error c₂h² + c₄h⁴ + …;
// the Neville tableau over h, h/2, h/4, … removes the even powers one by one, and the entry
// with the smallest change between successive orders is returned, with that change as its
// error estimate (Ridders 1982).
#ifndef NATGRAD_VERIFY_RICHARDSON_GRADIENT_H_
#define NATGRAD_VERIFY_RICHARDSON_GRADIENT_H_

#include <functional>

#include <Eigen/Core>

namespace natgrad::verify {

struct RichardsonOptions {
  double relative_step = 1e-3;  // h_i = relative_step · max(1, |x_i|)
  int levels = 6;               // h, h/2, …, h/2^(levels−1)

  // @throws std::invalid_argument naming the field: relative_step finite and > 0, levels ≥ 2.
  void Validate() const;
};

struct RichardsonGradient {
  Eigen::VectorXd gradient;
  Eigen::VectorXd error_estimate;  // per coordinate
};

// @throws std::invalid_argument as RichardsonOptions::Validate.
RichardsonGradient RichardsonDifferentiate(const std::function<double(const Eigen::VectorXd&)>& f,
                                           const Eigen::VectorXd& x,
                                           const RichardsonOptions& options = {});

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_RICHARDSON_GRADIENT_H_
