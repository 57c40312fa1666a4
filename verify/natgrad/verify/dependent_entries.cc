#include "natgrad/verify/dependent_entries.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

namespace natgrad::verify {
namespace {

// A spread below this fraction of the largest column's norm is round-off (of a regression or a
// ratio whose value is fixed, computed in doubles).
constexpr double kRoundOffSpread = 1e-10;

}  // namespace

EntryDependence FindEntryDependence(const Eigen::MatrixXd& samples) {
  if (samples.rows() < 2) {
    throw std::invalid_argument("finding dependent entries needs >= 2 samples, got " +
                                std::to_string(samples.rows()));
  }
  EntryDependence d;
  d.mean = samples.colwise().mean().transpose();
  const Eigen::MatrixXd centred = samples.rowwise() - d.mean.transpose();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(centred.rows(), centred.cols());
  qr.setThreshold(1e-9);
  qr.compute(centred);
  // Spread at round-off level of the values themselves is no variation: the relative
  // threshold alone would count it when every entry is such a constant.
  const double scale = samples.colwise().norm().maxCoeff();
  const bool varies = centred.colwise().norm().maxCoeff() > kRoundOffSpread * scale;
  for (Eigen::Index k = 0; varies && k < qr.rank(); ++k) {
    d.independent.push_back(qr.colsPermutation().indices()(k));
  }
  std::sort(d.independent.begin(), d.independent.end());
  for (Eigen::Index k = 0; k < samples.cols(); ++k) {
    if (!std::binary_search(d.independent.begin(), d.independent.end(), k))
      d.dependent.push_back(k);
  }
  const Eigen::MatrixXd basis = SelectColumns(centred, d.independent);
  d.coefficients.resize(static_cast<Eigen::Index>(d.dependent.size()), basis.cols());
  if (!d.dependent.empty() && basis.cols() > 0) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> basis_qr(basis);
    for (std::size_t j = 0; j < d.dependent.size(); ++j) {
      d.coefficients.row(static_cast<Eigen::Index>(j)) =
          basis_qr.solve(Eigen::VectorXd(centred.col(d.dependent[j]))).transpose();
    }
  }
  return d;
}

double EntryDependence::Predict(std::size_t j, const Eigen::VectorXd& x) const {
  double value = mean(dependent[j]);
  for (std::size_t k = 0; k < independent.size(); ++k) {
    value += coefficients(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) *
             (x(independent[k]) - mean(independent[k]));
  }
  return value;
}

Eigen::Index EntryDependence::FirstBrokenRelation(const Eigen::VectorXd& x) const {
  for (std::size_t j = 0; j < dependent.size(); ++j) {
    const double target = x(dependent[j]);
    if (!(std::abs(Predict(j, x) - target) <= 1e-8 * std::max(1.0, std::abs(target)))) {
      return dependent[j];
    }
  }
  return -1;
}

Eigen::MatrixXd SelectColumns(const Eigen::MatrixXd& samples,
                              const std::vector<Eigen::Index>& indices) {
  Eigen::MatrixXd selected(samples.rows(), static_cast<Eigen::Index>(indices.size()));
  for (std::size_t k = 0; k < indices.size(); ++k) {
    selected.col(static_cast<Eigen::Index>(k)) = samples.col(indices[k]);
  }
  return selected;
}

Eigen::VectorXd SelectEntries(const Eigen::VectorXd& x, const std::vector<Eigen::Index>& indices) {
  Eigen::VectorXd selected(static_cast<Eigen::Index>(indices.size()));
  for (std::size_t k = 0; k < indices.size(); ++k) {
    selected(static_cast<Eigen::Index>(k)) = x(indices[k]);
  }
  return selected;
}

}  // namespace natgrad::verify
