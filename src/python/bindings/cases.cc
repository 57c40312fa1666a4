// The harness's problems held as data (natgrad/verify/problem_case.h): what a property test
// prints about the case it shrank to, the documented file and the natgrad call that computes
// its references. natgrad.strategies draws them with Hypothesis.
#include <pybind11/stl.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>

#include "bindings.h"
#include "natgrad/verify/problem_case.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

template <class Case>
std::string Printed(const Case& c) {
  std::ostringstream out;
  out << c;
  return out.str();
}

// What LqCase and MdpCase have alike: the horizon, kind and seed, the problem, the exact cost, the
// reference command and the printing.
template <class Case>
void BindCaseMembers(py::class_<Case>& c) {
  c.def_readonly("horizon", &Case::horizon)
      .def_readonly("kind", &Case::kind)
      .def_readonly("seed", &Case::seed)
      .def("problem", &Case::ToProblem)
      .def("cost", &Case::Cost, py::arg("theta"),
           "The exact cost the targets differentiate: J_N, or J for DISCOUNTED.")
      .def("reference_command", &Case::ReferenceCommand, py::arg("path"))
      .def("__str__", &Printed<Case>)
      .def("__repr__", &Printed<Case>);
}

}  // namespace

void BindCases(py::module_& m) {
  using verify::HorizonKind;
  using verify::LqCase;
  using verify::MdpCase;
  py::enum_<HorizonKind>(m, "HorizonKind")
      .value("FINITE", HorizonKind::kFinite, "targets of J_N = E[sum_{t=0}^N gamma^t c_t]")
      .value("DISCOUNTED", HorizonKind::kDiscounted,
             "the same episodes judged against the infinite horizon J");

  py::class_<LqCase> lq(m, "LqCase",
                        "An LQ problem as data: system, policy, horizon N, kind and Monte Carlo "
                        "seed.\nstr() gives the family and sizes, the reference command and the "
                        "system file after a line 'case.json:'.");
  lq.def(py::init([](LinearQuadraticSystem system, GaussianLinearPolicy policy, int horizon,
                     HorizonKind kind, std::uint64_t seed) {
           return LqCase{std::move(system), std::move(policy), horizon, kind, seed};
         }),
         py::arg("system"), py::arg("policy"), py::arg("horizon"),
         py::arg("kind") = HorizonKind::kFinite, py::arg("seed") = 1)
      .def_readonly("system", &LqCase::system)
      .def_readonly("policy", &LqCase::policy)
      .def("file_text", &LqCase::SystemFile);
  BindCaseMembers(lq);

  py::class_<MdpCase> mdp(m, "MdpCase", "A finite-MDP problem as data, printed as LqCase is.");
  mdp.def(py::init([](FiniteMdp mdp, GibbsPolicy policy, int horizon, HorizonKind kind,
                      std::uint64_t seed) {
            return MdpCase{std::move(mdp), std::move(policy), horizon, kind, seed};
          }),
          py::arg("mdp"), py::arg("policy"), py::arg("horizon"),
          py::arg("kind") = HorizonKind::kFinite, py::arg("seed") = 1)
      .def_readonly("mdp", &MdpCase::mdp)
      .def_readonly("policy", &MdpCase::policy)
      .def("file_text", &MdpCase::ModelFile);
  BindCaseMembers(mdp);
}

}  // namespace natgrad::python
