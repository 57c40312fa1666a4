#include "natgrad/learners/trace.h"

#include <cmath>
#include <limits>

#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/stein_equation.h"

namespace natgrad {

double ClosedFormCostOrInfinity(const LinearQuadraticSystem& system,
                                const GaussianLinearPolicy& policy) {
  const double radius = std::sqrt(system.gamma()) *
                        reference::SpectralRadius(system.A() + system.B() * policy.K());
  if (!(radius < 1.0)) return std::numeric_limits<double>::infinity();
  return reference::DiscountedLqReference(system, policy).J();
}

}  // namespace natgrad
