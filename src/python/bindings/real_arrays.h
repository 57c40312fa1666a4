// pybind11's casters of Eigen's plain matrices and vectors, with one rule added: an array of
// complex numbers is refused (ValueError) instead of cast to real by NumPy, which drops the
// imaginary part with no more than a ComplexWarning. Every binding file includes this header in
// place of <pybind11/eigen.h>, so that all of them see the same casters.
#ifndef NATGRAD_PYTHON_REAL_ARRAYS_H_
#define NATGRAD_PYTHON_REAL_ARRAYS_H_

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>

#include <utility>

#include <Eigen/Core>

namespace natgrad::python {

// Whether NumPy reads `value` (an array, a list, a CPU tensor) as complex numbers: the rule of
// the casters below and of the estimators' and samplers' returns.
inline bool HoldsComplexNumbers(pybind11::handle value) {
  const pybind11::array given = pybind11::array::ensure(value);
  return given && given.dtype().kind() == 'c';
}

}  // namespace natgrad::python

namespace pybind11::detail {

// The caster of `Plain`: loads through pybind11's own caster of `Twin`, the same matrix without
// alignment (a distinct type, so that the specialisations below do not name themselves), and
// casts back as pybind11's does (a returned value moved into NumPy's care, a const reference
// viewed read-only for reference policies, copied otherwise).
template <typename Plain, typename Twin>
struct RealEigenCaster {
  using props = EigenProps<Plain>;
  PYBIND11_TYPE_CASTER(Plain, props::descriptor);

  bool load(handle src, bool convert) {
    if (convert && natgrad::python::HoldsComplexNumbers(src)) {
      throw value_error(
          "an array argument holds complex numbers: natgrad takes real ones (it would not "
          "drop the imaginary part; pass .real if that is meant)");
    }
    type_caster<Twin> twin;
    if (!twin.load(src, convert)) return false;
    value = static_cast<Twin&>(twin);
    return true;
  }
  static handle cast(Plain&& source, return_value_policy, handle) {
    return eigen_encapsulate<props>(new Plain(std::move(source)));
  }
  static handle cast(const Plain& source, return_value_policy policy, handle parent) {
    switch (policy) {
      case return_value_policy::reference: return eigen_ref_array<props>(source);
      case return_value_policy::reference_internal: return eigen_ref_array<props>(source, parent);
      default: return eigen_array_cast<props>(source);
    }
  }
};

template <>
struct type_caster<Eigen::MatrixXd>
    : RealEigenCaster<Eigen::MatrixXd,
                      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::DontAlign>> {};
template <>
struct type_caster<Eigen::VectorXd>
    : RealEigenCaster<Eigen::VectorXd, Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::DontAlign>> {
};

}  // namespace pybind11::detail

#endif  // NATGRAD_PYTHON_REAL_ARRAYS_H_
