// The movement-primitive reaching task (section 4.2, natgrad/dmp/reaching_task.h) as a
// Problem of the harness: episodes of the exploring policy around weights w, scored; targets
// from its open-loop LQ closed form, ∇J(w), F = ΦᵀΦ/σ² and F⁻¹∇J(w), which is also eNAC's
// limit (γ = 1). Part of the verify_reaching component, which needs the dmp component.
#ifndef NATGRAD_VERIFY_REACHING_PROBLEM_H_
#define NATGRAD_VERIFY_REACHING_PROBLEM_H_

#include <Eigen/Core>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/verify/problem.h"

namespace natgrad::verify {

// Components named "w[0]", "w[1]", …
// @throws std::invalid_argument if w has not one entry per weight of the task's primitive.
[[nodiscard]] Problem ReachingProblem(const ReachingTask& task, const Eigen::VectorXd& w);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_REACHING_PROBLEM_H_
