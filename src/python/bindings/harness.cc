// Verdicts with power on a Python estimator (natgrad/verify/verify_unbiased.h, verdict.h). The
// estimator is a callable batch -> array, called once per batch with the batch's arrays
// (batch_arrays.h). The check runs in C++ without the GIL, which is taken for each call of the
// estimator alone; nothing that refers to a Python object is copied without it.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "batch_arrays.h"
#include "bindings.h"
#include "natgrad/math/exact_number.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/sampler_check.h"
#include "natgrad/verify/verdict.h"
#include "natgrad/verify/verify_unbiased.h"
#include "real_arrays.h"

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

// A value returned by the user's code as float64 of `ndim` dimensions (a list, a NumPy
// array, a CPU tensor without grad: anything NumPy converts); `rule` says what was wanted
// ("the estimator must return a 1-d array").
Array ReturnedArray(const py::object& value, int ndim, const std::string& rule) {
  if (HoldsComplexNumbers(value)) {
    throw std::invalid_argument(rule +
                                " of real numbers, got complex ones (natgrad would not "
                                "drop the imaginary part; return .real if that is meant)");
  }
  Array a = Array::ensure(value);
  if (!a) {
    throw std::invalid_argument(rule + " of float numbers, got a " + TypeName(value) +
                                " NumPy cannot convert (a torch tensor needs .detach())");
  }
  if (a.ndim() != ndim) {
    throw std::invalid_argument(rule + ", got an array of shape " + ShapeText(a));
  }
  return a;
}

// `estimator` must outlive the returned functions: they refer to it (a copy would touch its
// reference count without the GIL).
verify::BatchEstimator VectorEstimator(const py::function& estimator) {
  return [&estimator](const EpisodeBatch& batch) -> Eigen::VectorXd {
    py::gil_scoped_acquire gil;
    const Array a = ReturnedArray(estimator(EstimatorArgument(batch)), 1,
                                  "the estimator must return a 1-d array");
    return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
  };
}

verify::MatrixEstimator MatrixEstimator(const py::function& estimator) {
  return [&estimator](const EpisodeBatch& batch) -> Eigen::MatrixXd {
    py::gil_scoped_acquire gil;
    const Array a = ReturnedArray(estimator(EstimatorArgument(batch)), 2,
                                  "the estimator must return a 2-d array");
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
  };
}

// The user's sampler draw(episodes, seed) -> (states [M, >= N + 1, n], costs [M, N + 1]) as
// the sampler check's EpisodeDraw (index_states: states [M, >= N + 1] of a finite MDP's
// indices, each a 1-vector); seed is the first 64-bit draw of natgrad's stream of the batch
// (distinct for every batch, the same at every replay). `draw` must outlive it.
verify::EpisodeDraw UserEpisodes(const py::function& draw, bool index_states) {
  const std::string states_shape = index_states ? "(M, N + 1)" : "(M, N + 1, n)";
  return [&draw, index_states, states_shape](RandomSeed first, int count) {
    py::gil_scoped_acquire gil;
    const py::object result = draw(count, first.Engine()());
    if (!py::isinstance<py::tuple>(result) || py::len(result) != 2) {
      throw std::invalid_argument("the sampler must return (states, costs), arrays of shapes " +
                                  states_shape + " and (M, N + 1), got a " + TypeName(result));
    }
    const Array states = ReturnedArray(result[py::int_(0)], index_states ? 2 : 3,
                                       "the sampler must return states of shape " + states_shape);
    const Array costs =
        ReturnedArray(result[py::int_(1)], 2, "the sampler must return costs of shape (M, N + 1)");
    if (states.shape(0) != count || costs.shape(0) != count) {
      throw std::invalid_argument("the sampler must return " + std::to_string(count) +
                                  " episodes, got states " + ShapeText(states) + " and costs " +
                                  ShapeText(costs));
    }
    const py::ssize_t n = index_states ? 1 : states.shape(2);
    std::vector<Episode> episodes(static_cast<std::size_t>(count));
    for (py::ssize_t e = 0; e < count; ++e) {
      Episode& episode = episodes[static_cast<std::size_t>(e)];
      for (py::ssize_t t = 0; t < states.shape(1); ++t) {
        const double* x = index_states ? states.data(e, t) : states.data(e, t, 0);
        episode.states.emplace_back(Eigen::Map<const Eigen::VectorXd>(x, n));
      }
      episode.costs.assign(costs.data(e, 0), costs.data(e, 0) + costs.shape(1));
    }
    return episodes;
  };
}

template <typename Check>
VerdictReport WithoutGil(const Check& check) {
  py::gil_scoped_release release;
  return check();
}

// A verdict's seed from Python: an int in [0, 2^64) (NumPy's integers too); None, 64 fresh bits
// from the operating system (the report names them, so the verdict still replays); a
// numpy.random.Generator, one draw of 64 bits from it (a seeded Generator gives the same seed every
// run).
std::uint64_t SeedOf(const py::object& seed) {
  const py::object limit = py::module_::import("builtins").attr("pow")(2, 64);
  if (seed.is_none()) {
    return py::module_::import("secrets").attr("randbits")(64).cast<std::uint64_t>();
  }
  if (py::isinstance(seed, py::module_::import("numpy.random").attr("Generator"))) {
    return seed.attr("integers")(0, limit, py::arg("dtype") = "uint64").cast<std::uint64_t>();
  }
  if (!py::hasattr(seed, "__index__") || py::isinstance<py::bool_>(seed)) {  // ints, NumPy's
    throw py::type_error(
        "seed: must be an int in [0, 2**64), None or a numpy.random.Generator, got " +
        std::string(py::str(py::type::of(seed))));
  }
  if (seed < py::int_(0) || seed >= limit) {
    throw std::invalid_argument("seed: must lie in [0, 2**64), got " + std::string(py::str(seed)));
  }
  return seed.cast<std::uint64_t>();
}

// The checks of VerdictOptions that need no problem (an absolute tolerance's length is the
// problem's to check).
void ValidateAlone(const VerdictOptions& options) {
  options.Validate(options.absolute_tolerance.size());
}

// A field of VerdictOptions whose setter refuses a value the options' checks refuse, leaving
// the options as they were.
template <typename Field>
void BindValidated(py::class_<VerdictOptions>& options, const char* name,
                   Field VerdictOptions::*field) {
  options.def_property(
      name, [field](const VerdictOptions& o) { return o.*field; },
      [field](VerdictOptions& o, Field value) {
        VerdictOptions changed = o;
        changed.*field = std::move(value);
        ValidateAlone(changed);
        o = std::move(changed);
      });
}

void BindOptions(py::module_& m) {
  py::enum_<verify::Stopping>(m, "Stopping",
                              "SEQUENTIAL: anytime-valid looks, stopping once decided (the "
                              "default); FIXED_SIZE: a pilot's plan, tested once.")
      .value("SEQUENTIAL", verify::Stopping::kSequential)
      .value("FIXED_SIZE", verify::Stopping::kFixedSize);
  const VerdictOptions defaults;
  py::class_<VerdictOptions> options(
      m, "VerdictOptions",
      "delta (relative_tolerance, or absolute_tolerance per component), alpha "
      "(false_failure_rate: P(fail) of an unbiased estimator),\nbeta (false_pass_rate: P(pass) "
      "of a bias beyond delta), the batch sizes tested each on its own, the pilot, the "
      "episode budget, the seed, the stopping design and whether to use the control variates.\n"
      "Checked when made and when a field is set: ValueError naming the field and the rule.");
  options
      .def(py::init([](double relative_tolerance, Eigen::VectorXd absolute_tolerance,
                       double false_failure_rate, double false_pass_rate,
                       std::vector<int> batch_sizes, int pilot_batches, long long max_episodes,
                       const py::object& seed, verify::Stopping stopping, bool control_variates,
                       double max_seconds,
                       std::function<void(const verify::VerdictProgress&)> progress) {
             VerdictOptions made{relative_tolerance,
                                 std::move(absolute_tolerance),
                                 false_failure_rate,
                                 false_pass_rate,
                                 std::move(batch_sizes),
                                 pilot_batches,
                                 max_episodes,
                                 SeedOf(seed),
                                 stopping,
                                 control_variates,
                                 max_seconds,
                                 std::move(progress)};
             ValidateAlone(made);
             return made;
           }),
           py::kw_only(), py::arg("relative_tolerance") = defaults.relative_tolerance,
           py::arg("absolute_tolerance") = Eigen::VectorXd(),
           py::arg("false_failure_rate") = defaults.false_failure_rate,
           py::arg("false_pass_rate") = defaults.false_pass_rate,
           py::arg("batch_sizes") = defaults.batch_sizes,
           py::arg("pilot_batches") = defaults.pilot_batches,
           py::arg("max_episodes") = defaults.max_episodes,
           py::arg("seed") = py::int_(defaults.seed), py::arg("stopping") = defaults.stopping,
           py::arg("control_variates") = defaults.control_variates,
           py::arg("max_seconds") = defaults.max_seconds, py::arg("progress") = py::none())
      .def_readwrite("progress", &VerdictOptions::progress);
  BindValidated(options, "relative_tolerance", &VerdictOptions::relative_tolerance);
  BindValidated(options, "absolute_tolerance", &VerdictOptions::absolute_tolerance);
  BindValidated(options, "false_failure_rate", &VerdictOptions::false_failure_rate);
  BindValidated(options, "false_pass_rate", &VerdictOptions::false_pass_rate);
  BindValidated(options, "batch_sizes", &VerdictOptions::batch_sizes);
  BindValidated(options, "pilot_batches", &VerdictOptions::pilot_batches);
  BindValidated(options, "max_episodes", &VerdictOptions::max_episodes);
  options.def_property(
      "seed", [](const VerdictOptions& o) { return o.seed; },
      [](VerdictOptions& o, const py::object& seed) { o.seed = SeedOf(seed); });
  BindValidated(options, "stopping", &VerdictOptions::stopping);
  BindValidated(options, "control_variates", &VerdictOptions::control_variates);
  BindValidated(options, "max_seconds", &VerdictOptions::max_seconds);
  // Pickled without a progress callback (a callable need not pickle): refused with one.
  options.def(py::pickle(
      [](const VerdictOptions& o) {
        if (o.progress) {
          throw py::type_error(
              "VerdictOptions with a progress callback cannot be pickled: set "
              "progress = None first");
        }
        return py::make_tuple(o.relative_tolerance, o.absolute_tolerance, o.false_failure_rate,
                              o.false_pass_rate, o.batch_sizes, o.pilot_batches, o.max_episodes,
                              o.seed, o.stopping, o.control_variates, o.max_seconds);
      },
      [](const py::tuple& t) {
        if (t.size() != 11) throw std::invalid_argument("a pickled VerdictOptions has 11 fields");
        VerdictOptions o;
        o.relative_tolerance = t[0].cast<double>();
        o.absolute_tolerance = t[1].cast<Eigen::VectorXd>();
        o.false_failure_rate = t[2].cast<double>();
        o.false_pass_rate = t[3].cast<double>();
        o.batch_sizes = t[4].cast<std::vector<int>>();
        o.pilot_batches = t[5].cast<int>();
        o.max_episodes = t[6].cast<long long>();
        o.seed = t[7].cast<std::uint64_t>();
        o.stopping = t[8].cast<verify::Stopping>();
        o.control_variates = t[9].cast<bool>();
        o.max_seconds = t[10].cast<double>();
        ValidateAlone(o);
        return o;
      }));
  options.def("__repr__", [](const VerdictOptions& o) {
    std::string sizes;
    for (const int m : o.batch_sizes) sizes += (sizes.empty() ? "" : ", ") + std::to_string(m);
    std::string absolute;
    for (Eigen::Index k = 0; k < o.absolute_tolerance.size(); ++k) {
      absolute += (k ? ", " : "") + FormatExactNumber(o.absolute_tolerance(k));
    }
    return "VerdictOptions(relative_tolerance=" + FormatExactNumber(o.relative_tolerance) +
           (absolute.empty() ? std::string() : ", absolute_tolerance=[" + absolute + "]") +
           ", false_failure_rate=" + FormatExactNumber(o.false_failure_rate) +
           ", false_pass_rate=" + FormatExactNumber(o.false_pass_rate) + ", batch_sizes=[" + sizes +
           "], pilot_batches=" + std::to_string(o.pilot_batches) +
           ", max_episodes=" + std::to_string(o.max_episodes) + ", seed=" + std::to_string(o.seed) +
           ", stopping=Stopping." +
           (o.stopping == verify::Stopping::kSequential ? "SEQUENTIAL" : "FIXED_SIZE") +
           ", control_variates=" + (o.control_variates ? "True" : "False") +
           ", max_seconds=" + FormatExactNumber(o.max_seconds) +
           (o.progress ? ", progress=<callback>)" : ")");
  });

  py::class_<verify::VerdictProgress>(
      m, "VerdictProgress",
      "Where a running verdict is: passed to VerdictOptions.progress after each look (sequential) "
      "or each batch size's test (fixed size), on the calling thread.")
      .def_readonly("episodes_per_batch", &verify::VerdictProgress::episodes_per_batch)
      .def_readonly("batches", &verify::VerdictProgress::batches)
      .def_readonly("episodes", &verify::VerdictProgress::episodes)
      .def_readonly("p_value", &verify::VerdictProgress::p_value)
      .def_readonly("bias_bound", &verify::VerdictProgress::bias_bound)
      .def_readonly("seconds", &verify::VerdictProgress::seconds);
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
      .def_readonly("untestable_condition", &SizeVerdict::untestable_condition)
      .def_readonly("constant_gap", &SizeVerdict::constant_gap)
      .def_readonly("false_failure_rate", &SizeVerdict::false_failure_rate)
      .def_readonly("controlled", &SizeVerdict::controlled)
      .def_readonly("variance_removed", &SizeVerdict::variance_removed)
      .def_readonly("out_of_time", &SizeVerdict::out_of_time)
      .def_readonly("mean", &SizeVerdict::mean)
      .def_readonly("z_scores", &SizeVerdict::z_scores)
      .def_readonly("bias_estimate", &SizeVerdict::bias_estimate)
      .def_readonly("bias_least", &SizeVerdict::bias_least)
      .def_readonly("bias_bound", &SizeVerdict::bias_bound)
      .def_readonly("detectable_bias", &SizeVerdict::detectable_bias);

  py::class_<VerdictReport>(
      m, "VerdictReport",
      "pass, fail or inconclusive, with the reason, each size's test and "
      "how to replay it; str() prints it as the C++ Describe(), the replay line in Python's "
      "terms.")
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
      .def("__str__",
           [](const VerdictReport& r) {
             return r.Describe("replay: natgrad.VerdictOptions(seed=" + std::to_string(r.seed) +
                               ", ...), the other options as they were");
           })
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
  // One definition a form of the policy (pybind11's variant caster needs alternatives that
  // can be default-constructed).
  const auto bind_sampler_check = [&m](auto policy_type) {
    using Policy = typename decltype(policy_type)::type;
    m.def(
        "verify_lq_sampler",
        [](const py::function& draw, const LinearQuadraticSystem& system, const Policy& policy,
           int horizon, const VerdictOptions& options, std::vector<int> steps) {
          return WithoutGil([&] {
            return verify::VerifyLqSampler(UserEpisodes(draw, false), system, policy, horizon,
                                           options, std::move(steps));
          });
        },
        py::arg("draw"), py::arg("system"), py::arg("policy"), py::arg("horizon"),
        py::arg("options") = VerdictOptions(), py::arg("steps") = std::vector<int>(),
        "The sampler check: are draw(M, seed) -> (states (M, N + 1, n), costs (M, N + 1)) the "
        "model's episodes?\nE[x_t], E[x_t x_t'] and E[c_t] at the checked steps against the "
        "exact ones, each to within delta of its own scale.");
  };
  bind_sampler_check(std::type_identity<GaussianLinearPolicy>{});
  bind_sampler_check(std::type_identity<ParameterisedGaussianPolicy>{});
  m.def(
      "verify_mdp_sampler",
      [](const py::function& draw, const FiniteMdp& mdp, const MdpPolicy& policy, int horizon,
         const VerdictOptions& options, std::vector<int> steps) {
        return WithoutGil([&] {
          return verify::VerifyMdpSampler(UserEpisodes(draw, true), mdp, policy, horizon, options,
                                          std::move(steps));
        });
      },
      py::arg("draw"), py::arg("mdp"), py::arg("policy"), py::arg("horizon"),
      py::arg("options") = VerdictOptions(), py::arg("steps") = std::vector<int>(),
      "The sampler check on a finite MDP: are draw(M, seed) -> (states (M, N + 1) of indices, "
      "costs (M, N + 1)) the model's episodes?\nPr[s_t = s] and E[c_t] at the checked steps "
      "against the exact ones (docs/verification.md).");
}

// A calibration run from Python: the user's verdict(seed) at consecutive seeds, in order, with
// the GIL held between the calls (each verdict releases it for its own C++ work).
void BindCalibration(py::module_& m) {
  using verify::RepeatedVerdicts;
  using verify::Verdict;
  py::class_<RepeatedVerdicts>(m, "RepeatedVerdicts",
                               "A verdict repeated at consecutive seeds (a calibration run).")
      .def_readonly("first_seed", &RepeatedVerdicts::first_seed)
      .def_readonly("verdicts", &RepeatedVerdicts::verdicts)
      .def("count", &RepeatedVerdicts::Count, py::arg("verdict"))
      .def("seeds", &RepeatedVerdicts::Seeds, py::arg("verdict"),
           "The seeds at which `verdict` came: the verdict at one of them replays it.")
      .def("upper_tail", &RepeatedVerdicts::UpperTail, py::arg("verdict"), py::arg("rate"),
           "P(Binomial(repetitions, rate) >= count(verdict)): small for FAIL at alpha when the "
           "verdict fails a correct estimator more often than it states.");
  m.def(
      "repeat_verdict",
      [](const py::function& verdict, std::uint64_t first_seed, int repetitions) {
        return verify::RepeatVerdict(
            [&verdict](std::uint64_t seed) {
              const py::object result = verdict(seed);
              if (py::isinstance<VerdictReport>(result)) {
                return result.cast<const VerdictReport&>().verdict;
              }
              if (!py::isinstance<Verdict>(result)) {
                throw std::invalid_argument(
                    "verdict(seed) must return a VerdictReport or a "
                    "Verdict, got a " +
                    TypeName(result));
              }
              return result.cast<Verdict>();
            },
            first_seed, repetitions);
      },
      py::arg("verdict"), py::arg("first_seed"), py::arg("repetitions"),
      "verdict(seed) at seed = first_seed ... first_seed + repetitions - 1, in order: how often "
      "it fails, passes and is inconclusive, and at which seeds (RepeatVerdict).");
}

}  // namespace

void BindHarness(py::module_& m) {
  BindOptions(m);
  BindReport(m);
  BindChecks(m);
  BindCalibration(m);
}

}  // namespace natgrad::python
