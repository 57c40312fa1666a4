#include "natgrad/math/regularised_solve.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>

namespace natgrad {

RegularisedSolution RegularisedSolve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  if (A.rows() != b.size() || A.rows() < A.cols() || A.cols() == 0) {
    throw std::invalid_argument("RegularisedSolve: A is " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", b has " + std::to_string(b.size()) +
                                " entries; need rows(A) = size(b) >= cols(A) >= 1");
  }
  if (!A.allFinite() || !b.allFinite()) {
    throw std::invalid_argument("RegularisedSolve: the system has non-finite entries");
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double s_max = s(0), s_min = s(s.size() - 1);
  const double condition = s_min > 0.0 ? s_max / s_min : std::numeric_limits<double>::infinity();
  const double lambda = (condition > kMaxCondition) ? s_max / std::sqrt(kMaxCondition) : 0.0;
  const Eigen::VectorXd filter =
      s.array() / (s.array().square() + lambda * lambda).max(std::numeric_limits<double>::min());
  const Eigen::VectorXd x = svd.matrixV() * (filter.cwiseProduct(svd.matrixU().transpose() * b));
  return {x, condition, lambda};
}

}  // namespace natgrad
