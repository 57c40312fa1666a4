// Verdicts with power on a Python estimator (natgrad/verify/verify_unbiased.h, verdict.h). The
// estimator is a callable batch -> array, called once per batch with the batch's arrays
// (batch_arrays.h). The check runs in C++ without the GIL, which is taken for each call of the
// estimator alone; nothing that refers to a Python object is copied without it.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "batch_arrays.h"
#include "bindings.h"
#include "natgrad/verify/verdict.h"
#include "natgrad/verify/verify_unbiased.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

using verify::EpisodeBatch;
using verify::Problem;
using verify::VerdictOptions;
using verify::VerdictReport;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string TypeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

std::string ShapeText(const Array& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) {
    text += (k ? ", " : "") + std::to_string(a.shape(k));
  }
  return text + (a.ndim() == 1 ? ",)" : ")");
}

// The estimator's return value as float64 of `ndim` dimensions (a list, a NumPy array, a CPU
// tensor without grad: anything NumPy converts).
Array EstimateArray(const py::object& value, int ndim, const char* wanted) {
  Array a = Array::ensure(value);
  if (!a) {
    throw std::invalid_argument("the estimator must return " + std::string(wanted) +
                                " of float numbers, got a " + TypeName(value) +
                                " NumPy cannot convert (a torch tensor needs .detach())");
  }
  if (a.ndim() != ndim) {
    throw std::invalid_argument("the estimator must return " + std::string(wanted) +
                                ", got an array of shape " + ShapeText(a));
  }
  return a;
}

// `estimator` must outlive the returned functions: they refer to it (a copy would touch its
// reference count without the GIL).
verify::BatchEstimator VectorEstimator(const py::function& estimator) {
  return [&estimator](const EpisodeBatch& batch) -> Eigen::VectorXd {
    py::gil_scoped_acquire gil;
    const Array a = EstimateArray(estimator(ToArrays(batch)), 1, "a 1-d array");
    return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
  };
}

verify::MatrixEstimator MatrixEstimator(const py::function& estimator) {
  return [&estimator](const EpisodeBatch& batch) -> Eigen::MatrixXd {
    py::gil_scoped_acquire gil;
    const Array a = EstimateArray(estimator(ToArrays(batch)), 2, "a 2-d array");
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
  };
}

template <typename Check>
VerdictReport WithoutGil(const Check& check) {
  py::gil_scoped_release release;
  return check();
}

void BindOptions(py::module_& m) {
  py::enum_<verify::Stopping>(m, "Stopping",
                              "SEQUENTIAL: anytime-valid looks, stopping once decided (the "
                              "default); FIXED_SIZE: a pilot's plan, tested once.")
      .value("SEQUENTIAL", verify::Stopping::kSequential)
      .value("FIXED_SIZE", verify::Stopping::kFixedSize);
  const VerdictOptions defaults;
  py::class_<VerdictOptions>(
      m, "VerdictOptions",
      "delta (relative_tolerance, or absolute_tolerance per component), alpha "
      "(false_failure_rate: P(fail) of an unbiased estimator),\nbeta (false_pass_rate: P(pass) "
      "of a bias beyond delta), the batch sizes tested each on its own, the pilot, the "
      "episode budget, the seed, the stopping design and whether to use the control variates.")
      .def(py::init([](double relative_tolerance, Eigen::VectorXd absolute_tolerance,
                       double false_failure_rate, double false_pass_rate,
                       std::vector<int> batch_sizes, int pilot_batches, long long max_episodes,
                       std::uint64_t seed, verify::Stopping stopping, bool control_variates) {
             return VerdictOptions{relative_tolerance,
                                   std::move(absolute_tolerance),
                                   false_failure_rate,
                                   false_pass_rate,
                                   std::move(batch_sizes),
                                   pilot_batches,
                                   max_episodes,
                                   seed,
                                   stopping,
                                   control_variates};
           }),
           py::kw_only(), py::arg("relative_tolerance") = defaults.relative_tolerance,
           py::arg("absolute_tolerance") = Eigen::VectorXd(),
           py::arg("false_failure_rate") = defaults.false_failure_rate,
           py::arg("false_pass_rate") = defaults.false_pass_rate,
           py::arg("batch_sizes") = defaults.batch_sizes,
           py::arg("pilot_batches") = defaults.pilot_batches,
           py::arg("max_episodes") = defaults.max_episodes, py::arg("seed") = defaults.seed,
           py::arg("stopping") = defaults.stopping,
           py::arg("control_variates") = defaults.control_variates)
      .def_readwrite("relative_tolerance", &VerdictOptions::relative_tolerance)
      .def_readwrite("absolute_tolerance", &VerdictOptions::absolute_tolerance)
      .def_readwrite("false_failure_rate", &VerdictOptions::false_failure_rate)
      .def_readwrite("false_pass_rate", &VerdictOptions::false_pass_rate)
      .def_readwrite("batch_sizes", &VerdictOptions::batch_sizes)
      .def_readwrite("pilot_batches", &VerdictOptions::pilot_batches)
      .def_readwrite("max_episodes", &VerdictOptions::max_episodes)
      .def_readwrite("seed", &VerdictOptions::seed)
      .def_readwrite("stopping", &VerdictOptions::stopping)
      .def_readwrite("control_variates", &VerdictOptions::control_variates);
}

void BindReport(py::module_& m) {
  py::enum_<verify::Verdict> verdict(m, "Verdict");
  verdict.value("PASS", verify::Verdict::kPass)
      .value("FAIL", verify::Verdict::kFail)
      .value("INCONCLUSIVE", verify::Verdict::kInconclusive);
  // "pass", "fail", "inconclusive", as the reports print it (assigned: a def would only add an
  // overload behind the enum's own __str__).
  verdict.attr("__str__") = py::cpp_function(&verify::VerdictName, py::is_method(verdict));

  using verify::SizeVerdict;
  py::class_<SizeVerdict>(m, "SizeVerdict", "One batch size's test.")
      .def_readonly("episodes_per_batch", &SizeVerdict::episodes_per_batch)
      .def_readonly("verdict", &SizeVerdict::verdict)
      .def_readonly("batches", &SizeVerdict::batches)
      .def_readonly("planned_batches", &SizeVerdict::planned_batches)
      .def_readonly("p_value", &SizeVerdict::p_value)
      .def_readonly("broken_relation", &SizeVerdict::broken_relation)
      .def_readonly("relation_gap", &SizeVerdict::relation_gap)
      .def_readonly("rare_deviation_bound", &SizeVerdict::rare_deviation_bound)
      .def_readonly("pilot_missed", &SizeVerdict::pilot_missed)
      .def_readonly("constant_gap", &SizeVerdict::constant_gap)
      .def_readonly("false_failure_rate", &SizeVerdict::false_failure_rate)
      .def_readonly("controlled", &SizeVerdict::controlled)
      .def_readonly("variance_removed", &SizeVerdict::variance_removed)
      .def_readonly("mean", &SizeVerdict::mean)
      .def_readonly("z_scores", &SizeVerdict::z_scores)
      .def_readonly("bias_bound", &SizeVerdict::bias_bound)
      .def_readonly("detectable_bias", &SizeVerdict::detectable_bias);

  py::class_<VerdictReport>(m, "VerdictReport",
                            "pass, fail or inconclusive, with the reason, each size's test and "
                            "how to replay it; str() prints it as the C++ Describe().")
      .def_readonly("verdict", &VerdictReport::verdict)
      .def_readonly("reason", &VerdictReport::reason)
      .def_readonly("statistic", &VerdictReport::statistic)
      .def_readonly("labels", &VerdictReport::labels)
      .def_readonly("target", &VerdictReport::target)
      .def_readonly("tolerance", &VerdictReport::tolerance)
      .def_readonly("sizes", &VerdictReport::sizes)
      .def_readonly("episodes", &VerdictReport::episodes)
      .def_readonly("seed", &VerdictReport::seed)
      .def_readonly("stopping", &VerdictReport::stopping)
      .def_readonly("control_variates", &VerdictReport::control_variates)
      .def_property_readonly("passed", &VerdictReport::passed)
      .def("__str__", &VerdictReport::Describe)
      .def("__repr__", [](const VerdictReport& r) {
        return std::string("<natgrad.VerdictReport: ") + verify::VerdictName(r.verdict) + ">";
      });
}

void BindChecks(py::module_& m) {
  m.def(
      "verify_unbiased",
      [](const py::function& estimator, const Problem& problem, const VerdictOptions& options) {
        return WithoutGil(
            [&] { return verify::VerifyUnbiased(VectorEstimator(estimator), problem, options); });
      },
      py::arg("estimator"), py::arg("problem"), py::arg("options") = VerdictOptions(),
      "The verdict on E[estimator(batch)] = problem.targets.gradient (Hotelling's T^2 at alpha "
      "for fail; the (1 - beta) region of the bias inside delta for pass).");
  m.def(
      "verify_expectation",
      [](const py::function& estimator, const Problem& problem, const Eigen::VectorXd& target,
         const VerdictOptions& options) {
        return WithoutGil([&] {
          return verify::VerifyExpectation(VectorEstimator(estimator), problem, target, options);
        });
      },
      py::arg("estimator"), py::arg("problem"), py::arg("target"),
      py::arg("options") = VerdictOptions(), "The verdict on E[estimator(batch)] = target.");
  m.def(
      "verify_consistent",
      [](const py::function& estimator, const Problem& problem, const Eigen::VectorXd& limit,
         const VerdictOptions& options) {
        return WithoutGil([&] {
          return verify::VerifyConsistent(VectorEstimator(estimator), problem, limit, options);
        });
      },
      py::arg("estimator"), py::arg("problem"), py::arg("limit"),
      py::arg("options") = VerdictOptions(),
      "The verdict on lim E[estimator(batch of n)] = limit, by the Richardson combination "
      "2 g(2n) - g(n) at n in options.batch_sizes.");
  m.def(
      "verify_fisher",
      [](const py::function& estimator, const Problem& problem, const VerdictOptions& options) {
        return WithoutGil(
            [&] { return verify::VerifyFisher(MatrixEstimator(estimator), problem, options); });
      },
      py::arg("estimator"), py::arg("problem"), py::arg("options") = VerdictOptions(),
      "The verdict on E[estimator(batch)] = problem.targets.fisher (d x d, upper triangle).");
}

}  // namespace

void BindHarness(py::module_& m) {
  BindOptions(m);
  BindReport(m);
  BindChecks(m);
}

}  // namespace natgrad::python
