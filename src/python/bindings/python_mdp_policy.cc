#include "python_mdp_policy.h"

#include <stdexcept>
#include <string>

#include "batch_arrays.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

void RequireCount(const char* name, Eigen::Index value) {
  if (value < 1) {
    throw std::invalid_argument(std::string("MdpPolicy: ") + name + " must be >= 1, got " +
                                std::to_string(value));
  }
}

// The subclass's `method`(state) as a rows × cols matrix (cols = 1: a vector of `rows`).
Eigen::MatrixXd Call(const MdpPolicy* policy, const char* method, Eigen::Index state,
                     Eigen::Index rows, Eigen::Index cols, const char* shape) {
  py::gil_scoped_acquire gil;
  const py::function override = py::get_override(policy, method);
  if (!override) {
    throw std::invalid_argument(std::string("a Python MdpPolicy must define ") + method +
                                "(state), returning " + shape);
  }
  const py::object value = override(state);
  if (HoldsComplexNumbers(value)) {
    throw std::invalid_argument(std::string(method) + "(" + std::to_string(state) +
                                ") returned complex numbers, need " + shape + " real ones");
  }
  const py::array_t<double, py::array::c_style | py::array::forcecast> array =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  const bool fits = array && array.size() == rows * cols &&
                    (cols == 1 ? array.ndim() == 1 : array.ndim() == 2 && array.shape(0) == rows);
  if (!fits) {
    throw std::invalid_argument(
        std::string(method) + "(" + std::to_string(state) + ") must return " + shape + ", got " +
        py::str(py::getattr(value, "shape", py::type::of(value))).cast<std::string>());
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(array.data(), rows, cols);
}

}  // namespace

PythonMdpPolicy::PythonMdpPolicy(Eigen::Index states, Eigen::Index actions, Eigen::Index parameters)
    : states_(states), actions_(actions), parameters_(parameters) {
  RequireCount("states", states);
  RequireCount("actions", actions);
  RequireCount("parameters", parameters);
}

Eigen::VectorXd PythonMdpPolicy::Probabilities(Eigen::Index state) const {
  return Call(this, "probabilities", state, actions_, 1, "an array of A probabilities");
}

Eigen::MatrixXd PythonMdpPolicy::Scores(Eigen::Index state) const {
  return Call(this, "scores", state, parameters_, actions_, "an array of shape (d, A)");
}

std::shared_ptr<MdpPolicy> HeldPolicy(py::object policy) {
  if (policy.is_none()) return nullptr;  // refused by the C++ callee, by name
  if (!py::isinstance<MdpPolicy>(policy)) {
    throw py::type_error("policy: must be a natgrad.MdpPolicy, got " +
                         py::str(py::type::of(policy)).cast<std::string>());
  }
  MdpPolicy* cpp = policy.cast<MdpPolicy*>();
  return {HeldWithoutGil(std::move(policy)), cpp};
}

}  // namespace natgrad::python
