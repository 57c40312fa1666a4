// The result every estimator returns: the estimate and how it was obtained.
#ifndef NATGRAD_ESTIMATORS_GRADIENT_ESTIMATE_H_
#define NATGRAD_ESTIMATORS_GRADIENT_ESTIMATE_H_

#include <Eigen/Core>

#include "natgrad/math/regularised_solve.h"

namespace natgrad {

struct GradientEstimate {
  Eigen::VectorXd gradient;  // what it estimates is stated by the function returning it
  SolveDiagnostics diagnostics;
};

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_GRADIENT_ESTIMATE_H_
