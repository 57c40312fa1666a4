#include "natgrad/learners/trace.h"

#include <cmath>
#include <limits>

#include "natgrad/math/stein_equation.h"
#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {

bool DiscountedCostExists(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy) {
  return system.gamma() < 1.0 &&
         std::sqrt(system.gamma()) * SpectralRadius(system.A() + system.B() * policy.K()) < 1.0;
}

double ClosedFormCostOrInfinity(const LinearQuadraticSystem& system,
                                const GaussianLinearPolicy& policy) {
  if (!DiscountedCostExists(system, policy)) return std::numeric_limits<double>::infinity();
  return reference::DiscountedLqReference(system, policy).J();
}

}  // namespace natgrad
