// E_{u~π(·|x)}[f(u)] for a one-action Gaussian policy by adaptive Gauss–Kronrod quadrature
// (Boost.Math) over the standardised action ε ∈ (−∞, ∞), u = Kx + σε: an independent route to
// the closed-form action integrals of eq. 19.
#ifndef NATGRAD_PROPERTIES_SUPPORT_QUADRATURE_H_
#define NATGRAD_PROPERTIES_SUPPORT_QUADRATURE_H_

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Core>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include "natgrad/model/gaussian_linear_policy.h"

namespace natgrad::properties {

// f maps an action (a 1-vector) to a matrix; the result is its expectation, entry by entry.
template <typename F>
Eigen::MatrixXd ExpectOverAction(const GaussianLinearPolicy& policy, const Eigen::VectorXd& x,
                                 F f) {
  const double mean = policy.Mean(x)(0), sigma = policy.Sigma()(0);
  const auto at = [&](double epsilon) {
    return f(Eigen::VectorXd::Constant(1, mean + sigma * epsilon));
  };
  const Eigen::MatrixXd shape = at(0.0);
  Eigen::MatrixXd result(shape.rows(), shape.cols());
  const double inf = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < shape.rows(); ++i) {
    for (Eigen::Index j = 0; j < shape.cols(); ++j) {
      result(i, j) = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
          [&](double epsilon) {
            return std::exp(-0.5 * epsilon * epsilon) / std::sqrt(2.0 * std::numbers::pi) *
                   at(epsilon)(i, j);
          },
          -inf, inf, 15, 1e-12);
    }
  }
  return result;
}

}  // namespace natgrad::properties

#endif  // NATGRAD_PROPERTIES_SUPPORT_QUADRATURE_H_
