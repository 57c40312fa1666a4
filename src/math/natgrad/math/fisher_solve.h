// The natural gradient F⁻¹g of a dense Fisher matrix F, by LDLT, refusing what double
// precision cannot give: a singular F, or an F whose entries have underflowed (a policy that
// is deterministic to working precision, e.g. a Gibbs policy at θ = ±1e300, has F and ∇J
// below DBL_MIN, where Eigen's LDLT would treat every pivot as zero and return 0). F and g are
// first scaled by one power of two (exact, and F⁻¹g is unchanged) so that F's largest entry
// is about 1.
#ifndef NATGRAD_MATH_FISHER_SOLVE_H_
#define NATGRAD_MATH_FISHER_SOLVE_H_

#include <string>

#include <Eigen/Core>

namespace natgrad {

// @throws std::invalid_argument "<what>: the Fisher matrix is singular (…)" if its smallest
//   LDLT pivot is at most 1e-12 of the largest, or "<what>: the Fisher matrix has underflowed
//   (…)" if its largest entry is below DBL_MIN / DBL_EPSILON ≈ 1e-292.
Eigen::VectorXd SolveFisherSystem(const Eigen::MatrixXd& F, const Eigen::VectorXd& g,
                                  const std::string& what);

}  // namespace natgrad

#endif  // NATGRAD_MATH_FISHER_SOLVE_H_
