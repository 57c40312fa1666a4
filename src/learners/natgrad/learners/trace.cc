#include "natgrad/learners/trace.h"

#include <cmath>
#include <stdexcept>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/stein_equation.h"
#include "natgrad/reference/discounted_lq_reference.h"

namespace natgrad {
namespace {

double ScaledSpectralRadius(const LinearQuadraticSystem& system,
                            const GaussianLinearPolicy& policy) {
  return std::sqrt(system.gamma()) * SpectralRadius(system.A() + system.B() * policy.K());
}

}  // namespace

bool DiscountedCostExists(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy) {
  return system.gamma() < 1.0 && ScaledSpectralRadius(system, policy) < 1.0;
}

std::optional<double> ClosedFormCost(const LinearQuadraticSystem& system,
                                     const GaussianLinearPolicy& policy) {
  if (!DiscountedCostExists(system, policy)) return std::nullopt;
  return reference::DiscountedLqReference(system, policy).J();
}

LearnerSummary SummariseRun(const std::string& learner, const LinearQuadraticSystem& system,
                            const GaussianLinearPolicy& final_policy, Trace trace,
                            const std::string& detail) {
  if (trace.empty()) throw std::invalid_argument(learner + ": a run's trace has no points");
  LearnerSummary s;
  const TracePoint& last = trace.back();
  s.message = learner + ": " + std::to_string(last.update) + " updates on " +
              std::to_string(last.samples) + " samples; ";
  if (last.J) {
    s.message += "final J = ";
    s.message += FormatNumber(*last.J);
  } else {
    s.termination = LearnerTermination::kUnstable;
    s.message += "the final policy is unstable, sqrt(gamma)*rho(A+BK) = ";
    s.message += FormatNumber(ScaledSpectralRadius(system, final_policy));
    s.message += system.gamma() < 1.0 ? " >= 1" : " with gamma = 1";
  }
  if (!detail.empty()) s.message += "; " + detail;
  s.trace = std::move(trace);
  return s;
}

}  // namespace natgrad
