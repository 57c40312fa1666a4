#include "batch_arrays.h"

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
                                ", episode 0's " + std::to_string(want_rows) + "x" +
                                std::to_string(want_cols) + ": a batch needs equal episodes");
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

// The raw episodes: the LQ vectors as float64 (T = double), the MDP indices (1-vectors) as int64.
template <typename T>
void SetPaths(const std::vector<Episode>& episodes, BatchArrays& arrays) {
  constexpr bool indices = std::is_integral_v<T>;
  const auto M = static_cast<py::ssize_t>(episodes.size());
  const std::size_t steps = episodes[0].actions.size();
  const Eigen::Index n = episodes[0].states[0].size(), m = episodes[0].actions[0].size();
  const auto N1 = static_cast<py::ssize_t>(steps);
  py::array_t<T> states(indices ? Shape{M, N1} : Shape{M, N1, n});
  py::array_t<T> final_states(indices ? Shape{M} : Shape{M, n});
  py::array_t<T> actions(indices ? Shape{M, N1} : Shape{M, N1, m});
  py::array_t<double> costs(Shape{M, N1});
  T *x = states.mutable_data(), *x_final = final_states.mutable_data(), *u = actions.mutable_data();
  double* c = costs.mutable_data();
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    const Episode& episode = episodes[e];
    RequireShape("the path", e, static_cast<Eigen::Index>(episode.states.size()),
                 static_cast<Eigen::Index>(episode.actions.size()),
                 static_cast<Eigen::Index>(steps + 1), static_cast<Eigen::Index>(steps));
    RequireShape("the costs", e, static_cast<Eigen::Index>(episode.costs.size()), 1,
                 static_cast<Eigen::Index>(steps), 1);
    x = CopyRows(episode.states, 0, steps, n, x);
    x_final = CopyRows(episode.states, steps, 1, n, x_final);
    u = CopyRows(episode.actions, 0, steps, m, u);
    c = std::copy(episode.costs.begin(), episode.costs.end(), c);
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
  const Eigen::Index d = first.scores.rows(), N1 = first.scores.cols(),
                     f = first.start_features.size();
  BatchArrays arrays;
  arrays.scores = py::array_t<double>(Shape{M, N1, d});
  arrays.discounted_costs = py::array_t<double>(Shape{M, N1});
  py::array_t<double> start_features(Shape{M, f});
  double *scores = arrays.scores.mutable_data(), *costs = arrays.discounted_costs.mutable_data(),
         *features = start_features.mutable_data();
  for (std::size_t e = 0; e < batch.scored.size(); ++e) {
    const EpisodeScores& episode = batch.scored[e];
    RequireShape("the score matrix", e, episode.scores.rows(), episode.scores.cols(), d, N1);
    RequireShape("the start features", e, episode.start_features.size(), 1, f, 1);
    // Column-major d × (N + 1) is row-major (N + 1) × d: one copy per episode.
    scores = std::copy_n(episode.scores.data(), d * N1, scores);
    costs = std::copy_n(episode.discounted_costs.data(), N1, costs);
    features = std::copy_n(episode.start_features.data(), f, features);
  }
  arrays.start_features = f > 0 ? py::object(std::move(start_features)) : py::none();
  arrays.gamma = batch.gamma;
  arrays.policy = batch.policy                 ? py::cast(*batch.policy)
                  : batch.parameterised_policy ? py::cast(*batch.parameterised_policy)
                                               : py::none();
  if (batch.episodes.empty()) {
    arrays.states = arrays.final_states = arrays.actions = arrays.costs = py::none();
  } else if (batch.policy || batch.parameterised_policy) {  // LQ: vectors of doubles
    SetPaths<double>(batch.episodes, arrays);
  } else {
    SetPaths<std::int64_t>(batch.episodes, arrays);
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
