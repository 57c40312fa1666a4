#include "natgrad/verify/matrix_entries.h"

namespace natgrad::verify {

Eigen::VectorXd UpperTriangle(const Eigen::MatrixXd& M) {
  Eigen::VectorXd v(M.rows() * (M.rows() + 1) / 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = i; j < M.cols(); ++j) v(k++) = M(i, j);
  }
  return v;
}

std::vector<std::string> UpperTriangleLabels(const std::vector<std::string>& names) {
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t j = i; j < names.size(); ++j) {
      std::string label = "(";
      label += names[i];
      label += ", ";
      label += names[j];
      label += ')';
      labels.push_back(std::move(label));
    }
  }
  return labels;
}

}  // namespace natgrad::verify
