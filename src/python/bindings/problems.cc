// The harness's problems in Python (natgrad/verify/problem.h): a sampler of seeded batches and
// the exact targets. A batch drawn here at (seed, stream) holds the episodes the C++ Problem
// draws there, bit for bit: both run the same sampler.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "batch_arrays.h"
#include "bindings.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/problem.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

// A batch is drawn in chunks of episodes, between which the interpreter's signals are checked
// (Ctrl-C ends a long draw within a chunk), and its memory is bounded up front: the first
// chunk's bytes an episode, times the episodes asked for, at most kMostBatchBytes.
constexpr int kEpisodesPerChunk = 1024;
constexpr double kMostBatchBytes = 8.0 * (1 << 30);

// What one episode of a batch holds, C++ side and NumPy side (a copy), vectors' headers too.
double EpisodeBytes(const verify::EpisodeBatch& batch) {
  constexpr double kVectorOverhead = 64.0;  // Eigen's pointer and size, malloc's header
  const EpisodeScores& scored = batch.scored.front();
  double numbers = static_cast<double>(scored.scores.size() + scored.discounted_costs.size() +
                                       scored.start_features.size());
  double vectors = 3.0;
  if (!batch.episodes.empty()) {
    const Episode& e = batch.episodes.front();
    for (const auto* path : {&e.states, &e.actions}) {
      for (const Eigen::VectorXd& v : *path) numbers += static_cast<double>(v.size());
      vectors += static_cast<double>(path->size());
    }
    numbers += static_cast<double>(e.costs.size());
  }
  return 2.0 * numbers * sizeof(double) + vectors * kVectorOverhead;
}

verify::EpisodeBatch SampleInChunks(const verify::Problem& problem, int episodes,
                                    std::uint64_t seed, std::uint64_t stream) {
  verify::EpisodeBatch batch;
  for (int first = 0; first == 0 || first < episodes; first += kEpisodesPerChunk) {
    const int count = std::min(kEpisodesPerChunk, episodes - first);
    verify::EpisodeBatch part;
    {
      py::gil_scoped_release release;
      part =
          problem.Sample(RandomSeed{seed, stream}.Offset(static_cast<std::uint64_t>(first)), count);
    }
    if (first == 0) {
      const double per_episode = EpisodeBytes(part), bytes = per_episode * episodes;
      if (bytes > kMostBatchBytes) {
        throw std::invalid_argument("episodes: " + std::to_string(episodes) + " episodes of " +
                                    FormatNumber(per_episode) + " bytes need " +
                                    FormatNumber(bytes / (1 << 30)) +
                                    " GiB; a batch may take at most 8 GiB (draw it in parts)");
      }
      batch = std::move(part);
    } else {
      for (auto& e : part.scored) batch.scored.push_back(std::move(e));
      for (auto& e : part.episodes) batch.episodes.push_back(std::move(e));
    }
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  return batch;
}

}  // namespace

void BindProblems(py::module_& m) {
  py::class_<BatchArrays>(
      m, "Batch",
      "M episodes of N + 1 steps, d parameters, as arrays. LQ: states x_0..x_N [M, N+1, n], "
      "final_states x_{N+1} [M, n],\nactions [M, N+1, m] (float64); finite MDPs: int64 indices "
      "[M, N+1] and [M]; the reaching task: None.\ncosts c_t [M, N+1] (undiscounted; None for "
      "the reaching task), scores grad log pi(u_t|x_t) [M, N+1, d],\ndiscounted_costs gamma^t "
      "c_t [M, N+1], start_features phi(x_0) [M, f] or None, gamma, and the LQ policy or None.\n"
      "lengths [M]: each episode's steps T_e. A finite-MDP episode that reached a terminal "
      "state s_T ends early;\nthe arrays are padded to the longest: past T_e the state stays "
      "s_T, the action is -1, costs and scores 0\n(sums over all steps then read the episode "
      "correctly).")
      .def_readonly("states", &BatchArrays::states)
      .def_readonly("final_states", &BatchArrays::final_states)
      .def_readonly("actions", &BatchArrays::actions)
      .def_readonly("costs", &BatchArrays::costs)
      .def_readonly("scores", &BatchArrays::scores)
      .def_readonly("discounted_costs", &BatchArrays::discounted_costs)
      .def_readonly("lengths", &BatchArrays::lengths)
      .def_readonly("start_features", &BatchArrays::start_features)
      .def_readonly("gamma", &BatchArrays::gamma)
      .def_readonly("policy", &BatchArrays::policy)
      .def_property_readonly("episodes",
                             [](const BatchArrays& b) { return b.discounted_costs.shape(0); })
      .def("__repr__", [](const BatchArrays& b) {
        return "<natgrad.Batch: " + std::to_string(b.scores.shape(0)) + " episodes of " +
               std::to_string(b.scores.shape(1)) + " steps, " + std::to_string(b.scores.shape(2)) +
               " parameters>";
      });

  py::class_<verify::ProblemTargets>(m, "ProblemTargets")
      .def_readonly("gradient", &verify::ProblemTargets::gradient,
                    "grad J_N, or grad J for the infinite-horizon families.")
      .def_readonly("fisher", &verify::ProblemTargets::fisher, "F_N, or F (eq. 18).")
      .def_readonly("natural_gradient", &verify::ProblemTargets::natural_gradient)
      .def_readonly("episodic_nac_limit", &verify::ProblemTargets::episodic_nac_limit,
                    "Table 2's w as episodes -> infinity, on these episodes.")
      .def_readonly("truncation_bias", &verify::ProblemTargets::truncation_bias,
                    "E[unbiased grad J_N estimator] - gradient: zero, or grad J_N - grad J when "
                    "episodes truncate an infinite horizon.");

  py::class_<verify::Problem>(
      m, "Problem",
      "A sampler of seeded batches coupled with the exact targets an estimator is judged "
      "against.\nEpisode e of a batch drawn at (seed, stream) uses the C++ stream (seed, stream "
      "+ e).")
      .def_static("finite_horizon_lq",
                  py::overload_cast<const LinearQuadraticSystem&, const GaussianLinearPolicy&, int>(
                      &verify::Problem::FiniteHorizonLq),
                  py::arg("system"), py::arg("policy"), py::arg("horizon"),
                  "Episodes of costs c_0..c_N; targets grad J_N, F_N, F_N^-1 grad J_N.")
      .def_static(
          "finite_horizon_lq",
          py::overload_cast<const LinearQuadraticSystem&, const ParameterisedGaussianPolicy&, int>(
              &verify::Problem::FiniteHorizonLq),
          py::arg("system"), py::arg("policy"), py::arg("horizon"),
          "The same in the policy's own theta (labels 'theta[p]').")
      .def_static("discounted_lq",
                  py::overload_cast<const LinearQuadraticSystem&, const GaussianLinearPolicy&, int>(
                      &verify::Problem::DiscountedLq),
                  py::arg("system"), py::arg("policy"), py::arg("horizon"),
                  "The same episodes against the infinite horizon: grad J, F (eq. 18), F^-1 "
                  "grad J.")
      .def_static(
          "discounted_lq",
          py::overload_cast<const LinearQuadraticSystem&, const ParameterisedGaussianPolicy&, int>(
              &verify::Problem::DiscountedLq),
          py::arg("system"), py::arg("policy"), py::arg("horizon"),
          "The same in the policy's own theta (labels 'theta[p]').")
      .def_static(
          "episodic_mdp",
          [](const FiniteMdp& mdp, py::object policy, int horizon) {
            return verify::Problem::EpisodicMdp(mdp, HeldPolicy(std::move(policy)), horizon);
          },
          py::arg("mdp"), py::arg("policy"), py::arg("horizon"),
          "Episodes of costs c_0 ... c_N of any MdpPolicy (GibbsPolicy, TabularMdpPolicy): "
          "grad J_N, F_N, eNAC's limit.")
      .def_static(
          "discounted_mdp",
          [](const FiniteMdp& mdp, py::object policy, int horizon) {
            return verify::Problem::DiscountedMdp(mdp, HeldPolicy(std::move(policy)), horizon);
          },
          py::arg("mdp"), py::arg("policy"), py::arg("horizon"),
          "The same episodes against the infinite horizon: grad J, F (eq. 18).")
      .def_property_readonly("description", &verify::Problem::description)
      .def_property_readonly("labels", &verify::Problem::labels,
                             "theta's entries by name ('K[0][1]', 'eta[0]', 'theta[2]', 'w[3]').")
      .def_property_readonly("targets", &verify::Problem::targets)
      .def(
          "sample",
          [](const verify::Problem& problem, int episodes, std::uint64_t seed,
             std::uint64_t stream) {
            if (!problem.natgrads_sampler()) {  // the user's sampler: its object, in one call
              verify::EpisodeBatch batch;
              {
                py::gil_scoped_release release;
                batch = problem.Sample({seed, stream}, episodes);
              }
              return EstimatorArgument(batch);
            }
            return py::cast(ToArrays(SampleInChunks(problem, episodes, seed, stream)));
          },
          py::arg("episodes"), py::arg("seed") = 1, py::arg("stream") = 0,
          "The batch of `episodes` episodes drawn from streams (seed, stream), (seed, stream + "
          "1), ... Raises ValueError if it would take more than 8 GiB; Ctrl-C interrupts it.")
      .def(
          "with_sampler",
          [](const verify::Problem& problem, const py::function& draw) {
            // Copies of the sampler share one reference to draw.
            const std::shared_ptr<const py::object> held = HeldWithoutGil(draw);
            return problem.WithSampler([held](RandomSeed first, int count) {
              py::gil_scoped_acquire gil;
              return ForeignBatch((*held)(count, first.Engine()()));
            });
          },
          py::arg("draw"),
          "The same targets, batches from draw(M, seed): whatever it returns is what the "
          "estimator receives\n(seed: distinct for every batch, the same at every replay). No "
          "control variates on such batches.")
      .def("__repr__",
           [](const verify::Problem& p) { return "<natgrad.Problem: " + p.description() + ">"; });
}

}  // namespace natgrad::python
