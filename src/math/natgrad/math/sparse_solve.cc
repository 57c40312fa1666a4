#include "natgrad/math/sparse_solve.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/CholmodSupport>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr double kFirstRidge = 1e-10;  // relative to max_i A_ii
constexpr double kLastRidge = 1e-4;
constexpr int kPowerIterations = 30;  // enough for the leading digit of κ

// The largest eigenvalue of a symmetric positive semi-definite operator by power iteration.
template <typename Apply>
double LargestEigenvalue(Apply apply, Eigen::Index n) {
  Eigen::VectorXd v = Eigen::VectorXd::Ones(n) / std::sqrt(static_cast<double>(n));
  double lambda = 0.0;
  for (int k = 0; k < kPowerIterations; ++k) {
    const Eigen::VectorXd next = apply(v);
    lambda = next.norm();
    if (!(lambda > 0.0)) return 0.0;
    v = next / lambda;
  }
  return lambda;
}

}  // namespace

RegularisedSolution SparseRegularisedSolve(const Eigen::SparseMatrix<double>& A,
                                           const Eigen::VectorXd& b) {
  if (A.rows() != A.cols() || A.rows() != b.size() || A.rows() == 0) {
    throw std::invalid_argument("SparseRegularisedSolve: A is " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", b has " + std::to_string(b.size()) +
                                " entries");
  }
  double scale = 0.0;
  for (int k = 0; k < A.outerSize(); ++k) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it) {
      if (!std::isfinite(it.value())) {
        throw std::invalid_argument("SparseRegularisedSolve: A has non-finite entries");
      }
      if (it.row() == it.col()) scale = std::max(scale, it.value());
    }
  }
  if (!b.allFinite()) throw std::invalid_argument("SparseRegularisedSolve: b is not finite");
  Eigen::SparseMatrix<double> identity(A.rows(), A.cols());
  identity.setIdentity();
  for (double ridge = 0.0; ridge <= kLastRidge * scale;
       ridge = ridge == 0.0 ? kFirstRidge * scale : 10.0 * ridge) {
    Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>> llt;
    llt.compute(ridge > 0.0 ? Eigen::SparseMatrix<double>(A + ridge * identity) : A);
    if (llt.info() != Eigen::Success) continue;
    const Eigen::VectorXd x = llt.solve(b);
    if (llt.info() != Eigen::Success || !x.allFinite()) continue;
    // κ of the matrix actually factorised: λ_max by power iteration, 1/λ_min by inverse
    // iteration through the factor.
    const Eigen::SparseMatrix<double> solved = ridge > 0.0 ? A + ridge * identity : A;
    const double lambda_max = LargestEigenvalue(
        [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(solved * v); }, A.rows());
    const double inverse_lambda_min = LargestEigenvalue(
        [&](const Eigen::VectorXd& v) { return Eigen::VectorXd(llt.solve(v)); }, A.rows());
    return {x, lambda_max * inverse_lambda_min, ridge};
  }
  throw std::invalid_argument(
      "SparseRegularisedSolve: A cannot be factorised even with a ridge "
      "of " +
      FormatNumber(kLastRidge * scale));
}

}  // namespace natgrad
