// The parts of the Python module `natgrad._natgrad`, one per layer it exposes; module.cc calls
// them in this order (a later part's signatures name the classes of an earlier one).
#ifndef NATGRAD_PYTHON_BINDINGS_H_
#define NATGRAD_PYTHON_BINDINGS_H_

#include <pybind11/pybind11.h>

namespace natgrad::python {

// LQ systems, the cart-pole, the Gaussian linear policy, finite MDPs, the Gibbs policy and their
// JSON files (model.cc).
void BindModel(pybind11::module_& m);
// The closed forms: LQ finite and infinite horizon, the Riccati gain, finite MDPs
// (references.cc).
void BindReferences(pybind11::module_& m);
// The harness's problems and their batches of episodes as arrays (problems.cc).
void BindProblems(pybind11::module_& m);
// The problems as printable data, LqCase and MdpCase (cases.cc).
void BindCases(pybind11::module_& m);
// Verdicts with power on a Python estimator (harness.cc).
void BindHarness(pybind11::module_& m);
// The reaching task, its closed form and its problem (reaching.cc; with the dmp component).
void BindReaching(pybind11::module_& m);

}  // namespace natgrad::python

#endif  // NATGRAD_PYTHON_BINDINGS_H_
