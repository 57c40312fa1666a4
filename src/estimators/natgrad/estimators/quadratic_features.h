// The paper's value-function basis for LQ problems (section 4.1):
// φ(x) = [x_1², x_1x_2, …, x_1x_n, x_2², …, x_n², 1]ᵀ, the upper-triangle monomials in
// row-major order and a constant: n(n+1)/2 + 1 features, enough to represent V^π(x) = xᵀPx + c
// exactly (v = [P_11, 2P_12, …, P_nn, c]).
#ifndef NATGRAD_ESTIMATORS_QUADRATIC_FEATURES_H_
#define NATGRAD_ESTIMATORS_QUADRATIC_FEATURES_H_

#include <Eigen/Core>

namespace natgrad {

Eigen::Index QuadraticFeatureCount(Eigen::Index state_dim);
Eigen::VectorXd QuadraticFeatures(const Eigen::VectorXd& x);
// The weights v with φ(x)ᵀv = xᵀPx + c for symmetric P.
Eigen::VectorXd QuadraticWeights(const Eigen::MatrixXd& P, double c);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_QUADRATIC_FEATURES_H_
