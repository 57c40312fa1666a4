// The extension module natgrad._natgrad; the package natgrad re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_natgrad, m) {
  m.doc() =
      "natgrad: exact references and verdicts with power for policy-gradient estimators\n"
      "(Peters, Vijayakumar & Schaal, Reinforcement Learning for Humanoid Robotics).\n\n"
      "C++ std::invalid_argument becomes ValueError with the same message.";
  natgrad::python::BindModel(m);
  natgrad::python::BindReferences(m);
  natgrad::python::BindProblems(m);
  natgrad::python::BindCases(m);
  natgrad::python::BindHarness(m);
#ifdef NATGRAD_PYTHON_REACHING
  natgrad::python::BindReaching(m);
#endif
}
