// What every learner yields: one point per policy update, with the closed-form cost of the
// policy it reached, for reports to plot.
#ifndef NATGRAD_LEARNERS_TRACE_H_
#define NATGRAD_LEARNERS_TRACE_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad {

struct TracePoint {
  long long update;       // 0 is the initial policy
  long long samples;      // transitions consumed so far (episodes × (N+1) for episodic learners)
  double seconds;         // simulated time, samples × the system's time step
  Eigen::VectorXd theta;  // θ after this update
  double J;               // closed-form J(θ) (infinite horizon), +∞ where it does not exist
};

using Trace = std::vector<TracePoint>;

// √γ·ρ(A+BK) < 1 (and γ < 1): the infinite-horizon J(θ) exists.
bool DiscountedCostExists(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy);

// J(θ) by DiscountedLqReference, or +∞ if it does not exist.
double ClosedFormCostOrInfinity(const LinearQuadraticSystem& system,
                                const GaussianLinearPolicy& policy);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_TRACE_H_
