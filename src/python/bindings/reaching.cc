// The movement-primitive reaching task of section 4.2 in Python, with its open-loop LQ closed
// form (docs/dmp.md) and as a harness problem. Built only with the dmp component (Ceres).
#include <pybind11/stl.h>

#include "bindings.h"
#include "natgrad/dmp/reaching_task.h"
#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/verify/reaching_problem.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {

void BindReaching(py::module_& m) {
  py::enum_<ForcingExploration>(m, "ForcingExploration")
      .value("PER_STEP", ForcingExploration::kPerStep, "sigma white noise on every f_k")
      .value("FEATURE_SPAN", ForcingExploration::kFeatureSpan,
             "the same noise projected on the features' span: w + delta, delta ~ N(0, "
             "sigma^2 (Phi'Phi)^-1)");

  using reference::OpenLoopLqReference;
  py::class_<OpenLoopLqReference>(
      m, "ReachingReference",
      "J(w) = E[C] (quadratic in w), grad J(w) = Hw + b, F = Phi'Phi / sigma^2, the natural "
      "gradient F^-1 grad J(w) and the minimiser -H^-1 b.")
      .def("J", &OpenLoopLqReference::J, py::arg("w"))
      .def("gradient", &OpenLoopLqReference::Gradient, py::arg("w"))
      .def("natural_gradient", &OpenLoopLqReference::NaturalGradient, py::arg("w"))
      .def("mean_states", &OpenLoopLqReference::MeanStates, py::arg("w"))
      .def_property_readonly("hessian", &OpenLoopLqReference::Hessian)
      .def_property_readonly("fisher", &OpenLoopLqReference::Fisher)
      .def_property_readonly("minimiser", &OpenLoopLqReference::Minimiser)
      .def_property_readonly("exploration_cost", &OpenLoopLqReference::ExplorationCost);

  py::class_<ReachingTask>(
      m, "ReachingTask",
      "A movement primitive from y_0 to g scored by C = c_1 sum_k qdot_k^2 + c_2 (q_N - g)^2, "
      "exploring on its forcing term.")
      .def_static("unit_reach", &UnitReach,
                  py::arg("exploration") = ForcingExploration::kFeatureSpan,
                  "10 basis functions, tau = 0.5 s in N = 100 steps, from 0 to 1, sigma = 3.")
      .def_property_readonly("start", &ReachingTask::start)
      .def_property_readonly("goal", &ReachingTask::goal)
      .def_property_readonly("sigma", &ReachingTask::sigma)
      .def_property_readonly("exploration", &ReachingTask::exploration)
      .def_property_readonly(
          "weight_count", [](const ReachingTask& task) { return task.primitive().weight_count(); })
      .def(
          "cost", [](const ReachingTask& task, const Eigen::VectorXd& w) { return task.Cost(w); },
          py::arg("w"), "C of the noise-free movement of w.")
      .def(
          "reference",
          [](const ReachingTask& task) { return OpenLoopLqReference(task.LqProblem()); },
          "The closed form of J(w), grad J(w) and F.");

  m.def("reaching_problem", &verify::ReachingProblem, py::arg("task"), py::arg("w"),
        "The task as a harness problem around weights w: targets grad J(w), F, F^-1 grad J(w) "
        "(also eNAC's limit).");
}

}  // namespace natgrad::python
