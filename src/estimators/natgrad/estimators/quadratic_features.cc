#include "natgrad/estimators/quadratic_features.h"

namespace natgrad {

Eigen::Index QuadraticFeatureCount(Eigen::Index n) { return n * (n + 1) / 2 + 1; }

Eigen::VectorXd QuadraticFeatures(const Eigen::VectorXd& x) {
  const Eigen::Index n = x.size();
  Eigen::VectorXd phi(QuadraticFeatureCount(n));
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) phi(k++) = x(i) * x(j);
  }
  phi(k) = 1.0;
  return phi;
}

Eigen::VectorXd QuadraticWeights(const Eigen::MatrixXd& P, double c) {
  const Eigen::Index n = P.rows();
  Eigen::VectorXd v(QuadraticFeatureCount(n));
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = i; j < n; ++j) v(k++) = (i == j ? 1.0 : 2.0) * P(i, j);
  }
  v(k) = c;
  return v;
}

}  // namespace natgrad
