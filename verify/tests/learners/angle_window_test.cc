#include "natgrad/learners/angle_window.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad {
namespace angle_window_test {

TEST(AngleWindow, AngleIsTheGeometricAngle) {
  EXPECT_NEAR(Angle(Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)), std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(Angle(Eigen::Vector2d(1, 0), Eigen::Vector2d(-2, 0)), std::numbers::pi, 1e-15);
  EXPECT_NEAR(Angle(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)), std::numbers::pi / 2, 1e-15);
}

TEST(AngleWindow, MetricAngleIsTheAngleAfterTheMetricsSquareRoot) {
  // In M = LLᵀ the angle between a and b is the Euclidean angle between Lᵀa and Lᵀb.
  Eigen::Matrix2d L;
  L << 2.0, 0.0, 1.0, 0.5;
  const Eigen::Matrix2d M = L * L.transpose();
  const Eigen::Vector2d a(1.0, -0.3), b(0.2, 0.9);
  EXPECT_NEAR(MetricAngle(a, b, M), Angle(L.transpose() * a, L.transpose() * b), 1e-14);
  EXPECT_NEAR(MetricAngle(a, b, Eigen::Matrix2d::Identity()), Angle(a, b), 1e-15);
  EXPECT_DOUBLE_EQ(MetricAngle(Eigen::Vector2d::Zero(), b, M), std::numbers::pi / 2.0);
}

TEST(AngleWindow, ConvergesOnlyWhenTheWholeWindowAgrees) {
  // h = 2: the three solutions before the newest must all lie within ε = 0.01 rad of it.
  AngleWindow window(2, 0.01);
  const auto at = [](double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); };
  EXPECT_FALSE(window.Converged(at(0.5)));
  EXPECT_FALSE(window.Converged(at(0.0)));
  EXPECT_FALSE(window.Converged(at(0.0)));
  EXPECT_FALSE(window.Converged(at(0.005)));  // 0.5 rad is still in the window
  EXPECT_TRUE(window.Converged(at(0.0)));     // window: 0, 0, 0.005
  window.Clear();
  EXPECT_FALSE(window.Converged(at(0.0)));
  EXPECT_THROW(AngleWindow(-1, 0.1), std::invalid_argument);
}

}  // namespace angle_window_test
}  // namespace natgrad
