// A RapidCheck generator of the movement-primitive reaching task (section 4.2) as a harness
// problem (reaching_problem.h): needs the dmp component, so it is apart from generators.h and
// header-only (link natgrad::verify_rapidcheck and natgrad::verify_reaching).
//
// The primitive has n ∈ [2, max_basis] evenly timed basis functions and τ = 0.5 s in N steps
// (N from `steps`); it reaches from 0 to g = 1 + k/4 (k ∈ [0, 8]), explored by σ from `sigmas`
// on every step or in the features' span; the weights w lie on a grid of 2.5 in [−20, 20].
// Shrinking: n towards 2, N, σ and the exploration towards the first of their lists, g
// towards 1, every weight towards 0 (the bare spring-damper).
#ifndef NATGRAD_VERIFY_RAPIDCHECK_REACHING_GENERATORS_H_
#define NATGRAD_VERIFY_RAPIDCHECK_REACHING_GENERATORS_H_

#include <cstdint>
#include <ostream>
#include <vector>

#include <Eigen/Core>
#include <rapidcheck.h>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/reaching_problem.h"

namespace natgrad::verify {

struct ReachingCase {
  ReachingTask task;
  Eigen::VectorXd w;
  std::uint64_t seed = 1;

  [[nodiscard]] Problem ToProblem() const { return ReachingProblem(task, w); }
};

// "reaching task: n = 2, N = 20 (τ = 0.5 s), 0 → 1, σ = 3 on the features' span, seed 0" and w.
inline std::ostream& operator<<(std::ostream& out, const ReachingCase& c) {
  const MovementPrimitive& p = c.task.primitive();
  out << "reaching task: n = " << p.weight_count() << ", N = " << p.steps() << " (tau = " << p.tau()
      << " s), " << c.task.start() << " -> " << c.task.goal() << ", sigma = " << c.task.sigma()
      << (c.task.exploration() == ForcingExploration::kFeatureSpan ? " on the features' span"
                                                                   : " on every step")
      << ", seed " << c.seed << "\nw = [";
  for (Eigen::Index i = 0; i < c.w.size(); ++i) out << (i > 0 ? ", " : "") << c.w(i);
  return out << "]\n";
}

struct ReachingCaseOptions {
  int max_basis = 5;                              // n ∈ [2, max_basis]
  std::vector<int> steps = {20, 50, 100};         // N, each ≥ 1
  std::vector<double> sigmas = {3.0, 1.0, 10.0};  // exploration σ, each > 0
};

// @throws std::invalid_argument (when the case is drawn) as MovementPrimitive and ReachingTask.
[[nodiscard]] inline rc::Gen<ReachingCase> GenReachingCase(
    const ReachingCaseOptions& options = {}) {
  return rc::gen::exec([options] {
    const int n = *rc::gen::inRange(2, options.max_basis + 1);
    const int steps = PickFirstShrinking(options.steps);
    const double sigma = PickFirstShrinking(options.sigmas);
    const bool span = *rc::gen::inRange(0, 2) == 0;
    const double goal = 1.0 + *rc::gen::inRange(0, 9) / 4.0;
    Eigen::VectorXd w(n);
    for (int i = 0; i < n; ++i) w(i) = PickGridEntry(2.5);
    const DmpConstants constants;
    const double tau = 0.5;
    ReachingTask task(MovementPrimitive(constants, GaussianBasis::EvenlyTimed(n, constants.alpha_x),
                                        tau, tau / steps, steps),
                      0.0, goal, ReachingCostWeights{},
                      span ? ForcingExploration::kFeatureSpan : ForcingExploration::kPerStep,
                      sigma);
    return ReachingCase{
        .task = std::move(task), .w = std::move(w), .seed = *rc::gen::arbitrary<std::uint64_t>()};
  });
}

}  // namespace natgrad::verify

// Properties taking `(const ReachingCase& c)`: the default options.
template <>
struct rc::Arbitrary<natgrad::verify::ReachingCase> {
  static Gen<natgrad::verify::ReachingCase> arbitrary() {
    return natgrad::verify::GenReachingCase();
  }
};

#endif  // NATGRAD_VERIFY_RAPIDCHECK_REACHING_GENERATORS_H_
