#include "natgrad/learners/angle_window.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace natgrad {
namespace {

TEST(AngleWindow, AngleIsTheGeometricAngle) {
  EXPECT_NEAR(Angle(Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1)), std::numbers::pi / 4, 1e-15);
  EXPECT_NEAR(Angle(Eigen::Vector2d(1, 0), Eigen::Vector2d(-2, 0)), std::numbers::pi, 1e-15);
  EXPECT_NEAR(Angle(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)), std::numbers::pi / 2, 1e-15);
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

}  // namespace
}  // namespace natgrad
