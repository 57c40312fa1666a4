#include "batch_arrays.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "natgrad/model/gaussian_linear_policy.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

using Shape = std::vector<py::ssize_t>;

void RequireShape(const char* what, std::size_t episode, Eigen::Index rows, Eigen::Index cols,
                  Eigen::Index want_rows, Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols) {
    throw std::invalid_argument(std::string(what) + " of episode " + std::to_string(episode) +
                                " is " + std::to_string(rows) + "x" + std::to_string(cols) +
                                ", need " + std::to_string(want_rows) + "x" +
                                std::to_string(want_cols));
  }
}

// Vectors v[first], v[first + 1], … of one episode laid out as rows from `out`.
template <typename T>
T* CopyRows(const std::vector<Eigen::VectorXd>& v, std::size_t first, std::size_t count,
            Eigen::Index width, T* out) {
  for (std::size_t t = first; t < first + count; ++t) {
    for (Eigen::Index k = 0; k < width; ++k) *out++ = static_cast<T>(v[t](k));
  }
  return out;
}

// The raw episodes: the LQ vectors as float64 (Number = double), the MDP indices (1-vectors) as
// int64. An episode of T_e < `steps` steps (one that reached a terminal state) stays at its last
// state with action −1 and cost 0.
template <typename Number>
void SetPaths(const std::vector<Episode>& episodes, py::ssize_t steps, BatchArrays& arrays) {
  constexpr bool indices = std::is_integral_v<Number>;
  const auto M = static_cast<py::ssize_t>(episodes.size());
  const Eigen::Index n = episodes[0].states[0].size();
  Eigen::Index m = 1;
  for (const Episode& episode : episodes) {
    if (!episode.actions.empty()) m = episode.actions[0].size();
  }
  py::array_t<Number> states(indices ? Shape{M, steps} : Shape{M, steps, n});
  py::array_t<Number> final_states(indices ? Shape{M} : Shape{M, n});
  py::array_t<Number> actions(indices ? Shape{M, steps} : Shape{M, steps, m});
  py::array_t<double> costs(Shape{M, steps});
  Number *x = states.mutable_data(), *x_final = final_states.mutable_data(),
         *u = actions.mutable_data();
  double* c = costs.mutable_data();
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const Episode& episode = episodes[e];
    const std::size_t T = episode.actions.size(), rest = static_cast<std::size_t>(steps) - T;
    RequireShape("the path", e, static_cast<Eigen::Index>(episode.states.size()),
                 static_cast<Eigen::Index>(episode.costs.size()), static_cast<Eigen::Index>(T + 1),
                 static_cast<Eigen::Index>(T));
    x = CopyRows(episode.states, 0, T, n, x);
    for (std::size_t t = 0; t < rest; ++t) x = CopyRows(episode.states, T, 1, n, x);
    x_final = CopyRows(episode.states, T, 1, n, x_final);
    u = CopyRows(episode.actions, 0, T, m, u);
    u = std::fill_n(u, static_cast<Eigen::Index>(rest) * m, static_cast<Number>(-1));
    c = std::copy(episode.costs.begin(), episode.costs.end(), c);
    c = std::fill_n(c, rest, 0.0);
  }
  arrays.states = std::move(states);
  arrays.final_states = std::move(final_states);
  arrays.actions = std::move(actions);
  arrays.costs = std::move(costs);
}

}  // namespace

BatchArrays ToArrays(const verify::EpisodeBatch& batch) {
  if (batch.scored.empty()) throw std::invalid_argument("a batch needs at least one episode");
  const EpisodeScores& first = batch.scored[0];
  const auto M = static_cast<py::ssize_t>(batch.scored.size());
  const Eigen::Index d = first.scores.rows(), f = first.start_features.size();
  Eigen::Index N1 = 0;
  for (const EpisodeScores& episode : batch.scored) N1 = std::max(N1, episode.scores.cols());
  BatchArrays arrays;
  arrays.scores = py::array_t<double>(Shape{M, N1, d});
  arrays.discounted_costs = py::array_t<double>(Shape{M, N1});
  arrays.lengths = py::array_t<std::int64_t>(Shape{M});
  py::array_t<double> start_features(Shape{M, f});
  double *scores = arrays.scores.mutable_data(), *costs = arrays.discounted_costs.mutable_data(),
         *features = start_features.mutable_data();
  std::int64_t* lengths = arrays.lengths.mutable_data();
  for (std::size_t e = 0; e < batch.scored.size(); ++e) {
    const EpisodeScores& episode = batch.scored[e];
    const Eigen::Index T = episode.scores.cols();
    RequireShape("the score matrix", e, episode.scores.rows(), T, d, T);
    RequireShape("the discounted costs", e, episode.discounted_costs.size(), 1, T, 1);
    RequireShape("the start features", e, episode.start_features.size(), 1, f, 1);
    // Column-major d × T is row-major T × d: one copy per episode; zeros past its end.
    scores = std::fill_n(std::copy_n(episode.scores.data(), d * T, scores), d * (N1 - T), 0.0);
    costs = std::fill_n(std::copy_n(episode.discounted_costs.data(), T, costs), N1 - T, 0.0);
    features = std::copy_n(episode.start_features.data(), f, features);
    lengths[e] = T;
  }
  arrays.start_features = f > 0 ? py::object(std::move(start_features)) : py::none();
  arrays.gamma = batch.gamma;
  arrays.policy = batch.policy                 ? py::cast(*batch.policy)
                  : batch.parameterised_policy ? py::cast(*batch.parameterised_policy)
                                               : py::none();
  if (batch.episodes.empty()) {
    arrays.states = arrays.final_states = arrays.actions = arrays.costs = py::none();
  } else if (batch.policy || batch.parameterised_policy) {  // LQ: vectors of doubles
    SetPaths<double>(batch.episodes, N1, arrays);
  } else {
    SetPaths<std::int64_t>(batch.episodes, N1, arrays);
  }
  return arrays;
}

py::object EstimatorArgument(const verify::EpisodeBatch& batch) {
  if (batch.foreign) return *static_cast<const py::object*>(batch.foreign.get());
  return py::cast(ToArrays(batch));
}

std::shared_ptr<const py::object> HeldWithoutGil(py::object object) {
  return {new py::object(std::move(object)), [](const py::object* held) {
            py::gil_scoped_acquire gil;
            delete held;
          }};
}

verify::EpisodeBatch ForeignBatch(py::object object) {
  verify::EpisodeBatch batch;
  batch.foreign = HeldWithoutGil(std::move(object));
  return batch;
}

}  // namespace natgrad::python
