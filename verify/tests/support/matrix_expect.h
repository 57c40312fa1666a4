// Shared matrix comparison for the GoogleTest suites: relative to the larger norm, so one
// tolerance serves matrices of any scale.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_MATRIX_EXPECT_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_MATRIX_EXPECT_H_

#include <algorithm>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace natgrad::testing {

// ‖actual − expected‖_F / max(‖expected‖_F, tiny).
inline double RelativeError(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).norm() / std::max(expected.norm(), 1e-300);
}

inline ::testing::AssertionResult MatricesNear(const Eigen::MatrixXd& actual,
                                               const Eigen::MatrixXd& expected,
                                               double relative_tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "shape " << actual.rows() << "x" << actual.cols()
                                         << " vs " << expected.rows() << "x" << expected.cols();
  }
  const double error = RelativeError(actual, expected);
  if (error <= relative_tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "relative error " << error << " > " << relative_tolerance << "\nactual:\n"
         << actual << "\nexpected:\n"
         << expected;
}

#define EXPECT_MATRICES_NEAR(actual, expected, tolerance) \
  EXPECT_TRUE(::natgrad::testing::MatricesNear((actual), (expected), (tolerance)))

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_MATRIX_EXPECT_H_
