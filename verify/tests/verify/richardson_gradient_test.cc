#include "natgrad/verify/richardson_gradient.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad::verify {
namespace richardson_gradient_test {

TEST(RichardsonGradient, DifferentiatesASmoothFunctionToNearRoundOff) {
  // f(x) = exp(x₀)·sin(x₁) + x₀³x₁, ∇f = [exp(x₀)sin(x₁) + 3x₀²x₁, exp(x₀)cos(x₁) + x₀³].
  const auto f = [](const Eigen::VectorXd& x) {
    return std::exp(x(0)) * std::sin(x(1)) + x(0) * x(0) * x(0) * x(1);
  };
  const Eigen::Vector2d x(0.7, -1.2);
  const Eigen::Vector2d exact(std::exp(0.7) * std::sin(-1.2) + 3 * 0.49 * -1.2,
                              std::exp(0.7) * std::cos(-1.2) + 0.343);
  const RichardsonGradient g = RichardsonDifferentiate(f, x);
  EXPECT_LT((g.gradient - exact).norm() / exact.norm(), 1e-11);
  EXPECT_LT(g.error_estimate.maxCoeff(), 1e-8);
}

TEST(RichardsonGradient, RefusesBadOptions) {
  const auto f = [](const Eigen::VectorXd& x) { return x.sum(); };
  EXPECT_THROW(RichardsonDifferentiate(f, Eigen::Vector2d(1, 2), {.levels = 1}),
               std::invalid_argument);
}

}  // namespace richardson_gradient_test
}  // namespace natgrad::verify
