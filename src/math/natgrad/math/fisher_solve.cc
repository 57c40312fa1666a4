#include "natgrad/math/fisher_solve.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr double kSingularPivot = 1e-12;  // relative LDLT pivot below which F is singular
// Below this an entry's products underflow and its own digits are being lost.
constexpr double kSmallestAccurate =
    std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon();

}  // namespace

Eigen::VectorXd SolveFisherSystem(const Eigen::MatrixXd& F, const Eigen::VectorXd& g,
                                  const std::string& what) {
  if (!F.allFinite()) {
    throw std::invalid_argument(what +
                                ": the Fisher matrix overflows double precision (its "
                                "state moments grow past 1.8e308: scale the system or the "
                                "horizon down)");
  }
  const double largest = F.cwiseAbs().maxCoeff();
  if (!(largest >= kSmallestAccurate)) {
    throw std::invalid_argument(what + ": the Fisher matrix has underflowed (largest entry " +
                                FormatNumber(largest) + " < " + FormatNumber(kSmallestAccurate) +
                                "): the score is zero to double precision, because the policy is "
                                "deterministic at this theta or no feature varies across a "
                                "state's actions, and the natural gradient cannot be computed");
  }
  const double scale = std::exp2(-std::round(std::log2(largest)));
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(scale * F);
  const Eigen::VectorXd D = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(D.minCoeff() > kSingularPivot * D.cwiseAbs().maxCoeff())) {
    throw std::invalid_argument(what + ": the Fisher matrix is singular (smallest LDLT pivot " +
                                FormatNumber(D.minCoeff() / scale) + ", largest " +
                                FormatNumber(D.cwiseAbs().maxCoeff() / scale) + ")");
  }
  return ldlt.solve(scale * g);
}

}  // namespace natgrad
