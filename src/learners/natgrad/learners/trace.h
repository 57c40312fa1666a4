// What every LQ learner returns, after Ceres' Solver::Summary: one trace point per policy
// update with the closed-form cost of the policy it reached, and how the run ended, as a
// status and a sentence.
#ifndef NATGRAD_LEARNERS_TRACE_H_
#define NATGRAD_LEARNERS_TRACE_H_

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad {

struct TracePoint {
  long long update;         // 0 is the initial policy
  long long samples;        // transitions consumed so far (episodes × (N+1) for episodic learners)
  double seconds;           // simulated time, samples × the system's time step
  Eigen::VectorXd theta;    // θ after this update
  std::optional<double> J;  // closed-form J(θ) (infinite horizon); empty where it does not exist
};

using Trace = std::vector<TracePoint>;

enum class LearnerTermination {
  kCompleted,  // every update the budget allows was made, and the final J(θ) exists
  kUnstable,   // the budget is spent, but the final closed loop has √γ·ρ(A+BK) ≥ 1: no J(θ)
};

struct LearnerSummary {
  Trace trace;
  LearnerTermination termination = LearnerTermination::kCompleted;
  std::string message;   // what the run did and how it ended, for a log line
  long long resets = 0;  // NAC: how often the transition stream left the acceptable region

  [[nodiscard]] bool completed() const { return termination == LearnerTermination::kCompleted; }
};

// The summary of a finished run whose last update reached `final_policy`: kCompleted or
// kUnstable, and a message naming the learner, its updates and samples, the final J(θ) or
// √γ·ρ(A+BK), and `detail` (empty, or a clause such as "12 resets").
// @throws std::invalid_argument if the trace is empty.
LearnerSummary SummariseRun(const std::string& learner, const LinearQuadraticSystem& system,
                            const GaussianLinearPolicy& final_policy, Trace trace,
                            const std::string& detail = "");

// √γ·ρ(A+BK) < 1 (and γ < 1): the infinite-horizon J(θ) exists.
bool DiscountedCostExists(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy);

// J(θ) by DiscountedLqReference where it exists.
std::optional<double> ClosedFormCost(const LinearQuadraticSystem& system,
                                     const GaussianLinearPolicy& policy);

}  // namespace natgrad

#endif  // NATGRAD_LEARNERS_TRACE_H_
