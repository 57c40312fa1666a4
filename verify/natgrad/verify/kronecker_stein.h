// Test oracle for small n only: the Stein equation X = F X Fᵀ + C as the n²×n² linear
// system (I − F ⊗ F) vec X = vec C, solved densely (O(n⁶): never use it beyond n ≈ 10).
#ifndef NATGRAD_VERIFY_KRONECKER_STEIN_H_
#define NATGRAD_VERIFY_KRONECKER_STEIN_H_

#include <Eigen/Dense>

namespace natgrad::verify {

inline Eigen::MatrixXd KroneckerStein(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C) {
  const Eigen::Index n = F.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(n * n, n * n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) M.block(a * n, b * n, n, n) -= F(a, b) * F;
  }
  const Eigen::VectorXd x = M.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(C.data(), n * n));
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_KRONECKER_STEIN_H_
