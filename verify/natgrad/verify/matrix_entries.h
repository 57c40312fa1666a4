// A symmetric matrix estimate as the vector the mean tests take: its upper triangle, row by
// row, (0, 0), (0, 1), …, (0, d − 1), (1, 1), …, with entries named by the pairs of the
// parameters' names.
#ifndef NATGRAD_VERIFY_MATRIX_ENTRIES_H_
#define NATGRAD_VERIFY_MATRIX_ENTRIES_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace natgrad::verify {

[[nodiscard]] Eigen::VectorXd UpperTriangle(const Eigen::MatrixXd& M);
// "(a, b)" for the entry of parameters a and b, in UpperTriangle's order.
[[nodiscard]] std::vector<std::string> UpperTriangleLabels(const std::vector<std::string>& names);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_MATRIX_ENTRIES_H_
