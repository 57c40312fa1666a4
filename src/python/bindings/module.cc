// The extension module natgrad._natgrad; the package natgrad re-exports it.
#include <pybind11/pybind11.h>

#include <chrono>

#include "bindings.h"
#include "natgrad/math/interruption.h"

namespace {

// Ctrl-C inside a long C++ call: natgrad's serial loops poll once a step; every 10 ms this
// looks at Python's pending signals (with the GIL), and a KeyboardInterrupt leaves the C++
// call as pybind11's error_already_set, which Python receives as the KeyboardInterrupt itself.
void PollPythonSignals() {
  using Clock = std::chrono::steady_clock;
  thread_local Clock::time_point next_look = Clock::now();
  const Clock::time_point now = Clock::now();
  if (now < next_look) return;
  next_look = now + std::chrono::milliseconds(10);
  const pybind11::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
}

}  // namespace

PYBIND11_MODULE(_natgrad, m) {
  m.doc() =
      "natgrad: exact references and verdicts with power for policy-gradient estimators\n"
      "(Peters, Vijayakumar & Schaal, Reinforcement Learning for Humanoid Robotics).\n\n"
      "C++ std::invalid_argument becomes ValueError with the same message.";
  m.attr("__version__") = NATGRAD_VERSION;  // the CMake project's version
  natgrad::SetInterruptionPoll(&PollPythonSignals);
  natgrad::python::BindModel(m);
  natgrad::python::BindReferences(m);
  natgrad::python::BindProblems(m);
  natgrad::python::BindCases(m);
  natgrad::python::BindHarness(m);
#ifdef NATGRAD_PYTHON_REACHING
  natgrad::python::BindReaching(m);
#endif
}
