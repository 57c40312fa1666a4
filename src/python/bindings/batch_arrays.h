// A batch of the harness's episodes (natgrad::verify::EpisodeBatch) as NumPy arrays, built once
// per batch: what a Python estimator receives.
#ifndef NATGRAD_PYTHON_BATCH_ARRAYS_H_
#define NATGRAD_PYTHON_BATCH_ARRAYS_H_

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <memory>

#include "natgrad/verify/problem.h"

namespace natgrad::python {

// M episodes of N + 1 steps, d parameters. LQ: states (x_0 … x_N) [M, N+1, n], final_states
// x_{N+1} [M, n], actions [M, N+1, m], float64; finite MDPs: the same as int64 indices [M, N+1]
// and [M]; the reaching task: None (its policy acts open loop). Every family: costs c_t [M, N+1]
// (None for the reaching task), scores ∇log π(u_t|x_t) [M, N+1, d], discounted_costs γ^t c_t
// [M, N+1], start_features φ(x_0) [M, f] (None if the family has none), gamma, and the LQ
// families' policy (None otherwise). Finite-MDP episodes that reached a terminal state s_T are
// padded to the batch's longest: lengths[e] = T_e, and past it the state stays s_T, the action
// is −1, costs, discounted costs and scores are 0 (the absorbing chain, which sums over all
// steps read correctly); final_states holds each episode's last state.
struct BatchArrays {
  pybind11::object states, final_states, actions, costs;
  pybind11::array_t<double> scores, discounted_costs;
  pybind11::array_t<std::int64_t> lengths;
  pybind11::object start_features;
  double gamma = 1.0;
  pybind11::object policy;
};

// Needs the GIL. @throws std::invalid_argument if the episodes differ in shape (other than
//   their length).
[[nodiscard]] BatchArrays ToArrays(const verify::EpisodeBatch& batch);

// What a Python estimator receives for the batch: the object a user's sampler returned
// (Problem.with_sampler), else ToArrays(batch). Needs the GIL.
[[nodiscard]] pybind11::object EstimatorArgument(const verify::EpisodeBatch& batch);
// `object` behind a pointer that C++ may copy without the GIL (a copy touches no Python
// reference count); the last copy's release takes the GIL. Needs the GIL.
[[nodiscard]] std::shared_ptr<const pybind11::object> HeldWithoutGil(pybind11::object object);
// A batch whose `foreign` holds `object` (a user's sampler's return value). Needs the GIL.
[[nodiscard]] verify::EpisodeBatch ForeignBatch(pybind11::object object);

}  // namespace natgrad::python

#endif  // NATGRAD_PYTHON_BATCH_ARRAYS_H_
