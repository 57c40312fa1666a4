#include "natgrad/math/matrix_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace natgrad {
namespace {

// All relative to the matrix's own scale (its largest entry), so that a rule holds or fails
// the same whatever units the matrix comes in: R = [[1e-14]] is as definite as R = [[1]].
constexpr double kSymmetryTolerance = 1e-10;      // well above round-off of inputs
constexpr double kSemidefiniteTolerance = 1e-10;  // eigen-solver round-off
constexpr double kDefiniteMargin = 1e-12;         // below it R⁻¹ is meaningless

double Scale(const Eigen::MatrixXd& M) { return M.size() == 0 ? 0.0 : M.cwiseAbs().maxCoeff(); }

double SmallestEigenvalue(const Eigen::MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(M, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0);
}

[[noreturn]] void Fail(const std::string& field, const std::string& rule,
                       const Eigen::MatrixXd& M) {
  throw std::invalid_argument(field + " " + rule + " (got " + FormatMatrix(M) + ")");
}

}  // namespace

std::string FormatNumber(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string FormatMatrix(const Eigen::MatrixXd& M) {
  std::ostringstream out;
  out.precision(6);
  out << '[';
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    if (i > 0) out << "; ";
    for (Eigen::Index j = 0; j < M.cols(); ++j) out << (j > 0 ? ", " : "") << M(i, j);
  }
  out << ']';
  return out.str();
}

void RequireInClosedInterval(const std::string& field, double value, double low, double high) {
  if (!(value >= low && value <= high)) {
    throw std::invalid_argument(field + " must lie in [" + FormatNumber(low) + ", " +
                                FormatNumber(high) + "], got " + FormatNumber(value));
  }
}

void RequirePositive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(field + " must be finite and > 0, got " + FormatNumber(value));
  }
}

void RequireCount(const std::string& field, Eigen::Index value, Eigen::Index least) {
  if (value < least) {
    throw std::invalid_argument(field + " must be >= " + std::to_string(least) + ", got " +
                                std::to_string(value));
  }
}

Eigen::Index CheckedSize(const std::string& what, Eigen::Index a, Eigen::Index b, Eigen::Index c) {
  Eigen::Index product = 0, sum = 0;
  if (a < 0 || b < 0 || c < 0 || __builtin_mul_overflow(a, b, &product) ||
      __builtin_add_overflow(product, c, &sum)) {
    // Built by appending: GCC 12 warns falsely on " + " + string.
    std::string message = what + " = " + std::to_string(a) + "·" + std::to_string(b);
    if (c != 0) message.append(" + ").append(std::to_string(c));
    message.append(" is not a size (negative, or past ")
        .append(std::to_string(Eigen::NumTraits<Eigen::Index>::highest()))
        .append(")");
    throw std::invalid_argument(message);
  }
  return sum;
}

void RequireFreeIndices(const std::vector<Eigen::Index>& free, Eigen::Index count) {
  std::vector<bool> taken(static_cast<std::size_t>(count), false);
  for (const Eigen::Index p : free) {
    if (p < 0 || p >= count || taken[static_cast<std::size_t>(p)]) {
      throw std::invalid_argument("free parameter index " + std::to_string(p) +
                                  (p < 0 || p >= count
                                       ? " must lie in [0, " + std::to_string(count) + ")"
                                       : " is given twice"));
    }
    taken[static_cast<std::size_t>(p)] = true;
  }
}

void RequireLength(const std::string& field, Eigen::Index length, Eigen::Index want) {
  if (length != want) {
    throw std::invalid_argument(field + " must have length " + std::to_string(want) + ", got " +
                                std::to_string(length));
  }
}

void RequireShape(const std::string& field, const Eigen::MatrixXd& M, Eigen::Index rows,
                  Eigen::Index cols) {
  if (M.rows() != rows || M.cols() != cols) {
    throw std::invalid_argument(field + " must be " + std::to_string(rows) + "x" +
                                std::to_string(cols) + ", got " + std::to_string(M.rows()) + "x" +
                                std::to_string(M.cols()));
  }
}

void RequireFinite(const std::string& field, const Eigen::MatrixXd& M) {
  if (!M.allFinite()) Fail(field, "must have finite entries", M);
}

void RequireSymmetric(const std::string& field, const Eigen::MatrixXd& M) {
  RequireFinite(field, M);
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * Scale(M)) {
    Fail(field, "must be symmetric", M);
  }
}

void RequirePositiveSemidefinite(const std::string& field, const Eigen::MatrixXd& M) {
  RequireSymmetric(field, M);
  const double lambda_min = SmallestEigenvalue(M);
  if (lambda_min < -kSemidefiniteTolerance * Scale(M)) {
    Fail(field, "must be positive semi-definite, smallest eigenvalue " + FormatNumber(lambda_min),
         M);
  }
}

void RequirePositiveDefinite(const std::string& field, const Eigen::MatrixXd& M) {
  RequireSymmetric(field, M);
  const double lambda_min = SmallestEigenvalue(M);
  if (lambda_min <= kDefiniteMargin * Scale(M)) {
    Fail(field, "must be positive definite, smallest eigenvalue " + FormatNumber(lambda_min), M);
  }
}

}  // namespace natgrad
