// A finite-MDP policy written in Python: a subclass of natgrad.MdpPolicy that defines
// probabilities(s) and scores(s), evaluated on demand state by state (nothing tabulated, so an
// MDP too large for a TabularMdpPolicy's S·A·(d + 1) numbers can be used). C++ calls it with
// the GIL taken for each call, from any thread.
#ifndef NATGRAD_PYTHON_PYTHON_MDP_POLICY_H_
#define NATGRAD_PYTHON_PYTHON_MDP_POLICY_H_

#include <pybind11/pybind11.h>

#include <memory>

#include "natgrad/model/mdp_policy.h"

namespace natgrad::python {

class PythonMdpPolicy : public MdpPolicy {
 public:
  // @throws std::invalid_argument unless states, actions and parameters are >= 1.
  PythonMdpPolicy(Eigen::Index states, Eigen::Index actions, Eigen::Index parameters);

  Eigen::Index ParameterCount() const override { return parameters_; }
  Eigen::Index state_count() const override { return states_; }
  Eigen::Index action_count() const override { return actions_; }
  // What the subclass's probabilities(s) returns: A numbers. @throws std::invalid_argument
  //   naming the state and the shape if it returns another, or the subclass has no such method.
  Eigen::VectorXd Probabilities(Eigen::Index state) const override;
  // What its scores(s) returns: d × A, column a = ∇_θ log π(a|s). @throws as Probabilities.
  Eigen::MatrixXd Scores(Eigen::Index state) const override;

 private:
  Eigen::Index states_, actions_, parameters_;
};

// The C++ policy of a Python object (any natgrad.MdpPolicy) that also keeps the Python object
// alive, so that a C++ holder (a Problem) keeps a subclass's Python methods; null for None.
// Needs the GIL. @throws pybind11::type_error for an object of another type.
[[nodiscard]] std::shared_ptr<MdpPolicy> HeldPolicy(pybind11::object policy);

}  // namespace natgrad::python

#endif  // NATGRAD_PYTHON_PYTHON_MDP_POLICY_H_
