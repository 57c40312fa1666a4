// Validation helpers shared by the model constructors: each throws std::invalid_argument
// whose message names the field and the rule it broke, with the offending value.
#ifndef NATGRAD_MATH_MATRIX_CHECKS_H_
#define NATGRAD_MATH_MATRIX_CHECKS_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace natgrad {

// Renders a number with 6 significant digits (%.6g), for error messages.
std::string FormatNumber(double v);
// Renders a matrix on one line, rows separated by ';', for error messages.
std::string FormatMatrix(const Eigen::MatrixXd& M);

// @throws std::invalid_argument "<field> must lie in [low, high], got <value>" otherwise.
void RequireInClosedInterval(const std::string& field, double value, double low, double high);
// @throws std::invalid_argument "<field> must be finite and > 0, got <value>" otherwise.
void RequirePositive(const std::string& field, double value);
// A size the caller gives (states, actions, dimensions): @throws std::invalid_argument
// "<field> must be >= <least>, got <value>" otherwise.
void RequireCount(const std::string& field, Eigen::Index value, Eigen::Index least = 1);
// a·b + c for sizes a, b, c ≥ 0 (the entries of S·A rows, of m·n + m parameters), or
// @throws std::invalid_argument naming `what` and the factors when it exceeds Eigen::Index,
// so that a product that would wrap round is refused instead of matching a small size.
Eigen::Index CheckedSize(const std::string& what, Eigen::Index a, Eigen::Index b,
                         Eigen::Index c = 0);
// Indices into θ of `count` entries, each once: @throws std::invalid_argument "free parameter
// index <i> must lie in [0, count)" or "… is given twice" otherwise.
void RequireFreeIndices(const std::vector<Eigen::Index>& free, Eigen::Index count);
// @throws std::invalid_argument "<field> must have length <want>, got <length>" otherwise.
void RequireLength(const std::string& field, Eigen::Index length, Eigen::Index want);
// @throws std::invalid_argument unless M is rows×cols.
void RequireShape(const std::string& field, const Eigen::MatrixXd& M, Eigen::Index rows,
                  Eigen::Index cols);
// @throws std::invalid_argument if any entry is NaN or infinite.
void RequireFinite(const std::string& field, const Eigen::MatrixXd& M);
// @throws std::invalid_argument unless |M − Mᵀ| ≤ 1e-10·max(1, max|M|) entrywise.
void RequireSymmetric(const std::string& field, const Eigen::MatrixXd& M);
// Symmetric, and its smallest eigenvalue ≥ −1e-10·max(1, max|M|) (semi-definite) or
// > 1e-12·max(1, max|M|) (definite). @throws std::invalid_argument otherwise.
void RequirePositiveSemidefinite(const std::string& field, const Eigen::MatrixXd& M);
void RequirePositiveDefinite(const std::string& field, const Eigen::MatrixXd& M);

}  // namespace natgrad

#endif  // NATGRAD_MATH_MATRIX_CHECKS_H_
