// The model layer in Python: LQ systems and the Gaussian linear policy (eq. 19), finite MDPs,
// their policies (the Gibbs policy, any policy as a table of π and its Jacobian), and their
// JSON files (docs/system-file.md, docs/mdp-file.md).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cerrno>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "bindings.h"
#include "natgrad/io/mdp_file.h"
#include "natgrad/io/system_file.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/model/finite_mdp.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/model/parameterised_gaussian_policy.h"
#include "natgrad/model/tabular_mdp_policy.h"
#include "python_mdp_policy.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;
using CArray =
    py::array_t<double, py::array::c_style | py::array::forcecast>;  // C order, as doubles

// P[a, s, s'] = P(s'|s, a) as FiniteMdp's sparse rows (the exact zeros dropped).
std::vector<FiniteMdp::Transitions> SparseTransitions(const CArray& P) {
  if (P.ndim() != 3 || P.shape(1) != P.shape(2)) {
    throw std::invalid_argument(
        "transitions: must be an array of shape (A, S, S) with P[a, s, s'] = P(s'|s, a), got " +
        std::to_string(P.ndim()) + " dimensions");
  }
  const auto p = P.unchecked<3>();
  std::vector<FiniteMdp::Transitions> transitions;
  for (py::ssize_t a = 0; a < P.shape(0); ++a) {
    std::vector<Eigen::Triplet<double>> entries;
    for (py::ssize_t s = 0; s < P.shape(1); ++s) {
      for (py::ssize_t next = 0; next < P.shape(2); ++next) {
        if (p(a, s, next) != 0.0) entries.emplace_back(s, next, p(a, s, next));
      }
    }
    FiniteMdp::Transitions matrix(P.shape(1), P.shape(2));
    matrix.setFromTriplets(entries.begin(), entries.end());
    transitions.push_back(std::move(matrix));
  }
  return transitions;
}

// The C++ accessors take indices and vectors unchecked: Python gets a ValueError instead.
void RequireIndex(const char* name, Eigen::Index value, Eigen::Index count) {
  if (value < 0 || value >= count) {
    throw std::invalid_argument(std::string(name) + ": must lie in [0, " +
                                std::to_string(count - 1) + "], got " + std::to_string(value));
  }
}

double SystemCost(const LinearQuadraticSystem& system, const Vector& x, const Vector& u) {
  RequireLength("x", x.size(), system.state_dim());
  RequireLength("u", u.size(), system.action_dim());
  return system.Cost(x, u);
}

Matrix DenseTransition(const FiniteMdp& mdp, Eigen::Index action) {
  RequireIndex("action", action, mdp.action_count());
  return Matrix(mdp.P(action));
}

Vector PolicyProbabilities(const MdpPolicy& policy, Eigen::Index state) {
  RequireIndex("state", state, policy.state_count());
  return policy.Probabilities(state);
}

Matrix PolicyScores(const MdpPolicy& policy, Eigen::Index state) {
  RequireIndex("state", state, policy.state_count());
  return policy.Scores(state);
}

Vector PolicyScore(const MdpPolicy& policy, Eigen::Index state, Eigen::Index action) {
  RequireIndex("state", state, policy.state_count());
  RequireIndex("action", action, policy.action_count());
  return policy.Score(state, action);
}

// jacobian[s, a, p] = ∂π(a|s)/∂θ_p as TabularMdpPolicy's rows s·A + a.
TabularMdpPolicy TabularPolicy(Matrix probabilities, const CArray& jacobian) {
  if (jacobian.ndim() != 3 || jacobian.shape(0) != probabilities.rows() ||
      jacobian.shape(1) != probabilities.cols()) {
    throw std::invalid_argument(
        "jacobian: must be an array of shape (S, A, d) = (" + std::to_string(probabilities.rows()) +
        ", " + std::to_string(probabilities.cols()) +
        ", d) with jacobian[s, a, p] = d pi(a|s) / d theta_p, got " +
        std::to_string(jacobian.ndim()) + " dimensions" +
        (jacobian.ndim() == 3 ? " of shape (" + std::to_string(jacobian.shape(0)) + ", " +
                                    std::to_string(jacobian.shape(1)) + ", " +
                                    std::to_string(jacobian.shape(2)) + ")"
                              : std::string()));
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  const Eigen::Map<const RowMajor> rows(jacobian.data(), jacobian.shape(0) * jacobian.shape(1),
                                        jacobian.shape(2));
  return TabularMdpPolicy(std::move(probabilities), Matrix(rows));
}

// A finite MDP's picklable state: per action its non-zero transitions as (rows, columns,
// probabilities), then costs, start, gamma and the terminal states.
py::tuple MdpState(const FiniteMdp& mdp) {
  py::list transitions;
  for (Eigen::Index a = 0; a < mdp.action_count(); ++a) {
    std::vector<Eigen::Index> rows, columns;
    std::vector<double> values;
    for (Eigen::Index s = 0; s < mdp.P(a).outerSize(); ++s) {
      for (FiniteMdp::Transitions::InnerIterator it(mdp.P(a), s); it; ++it) {
        rows.push_back(s);
        columns.push_back(it.col());
        values.push_back(it.value());
      }
    }
    transitions.append(py::make_tuple(rows, columns, values));
  }
  return py::make_tuple(transitions, mdp.costs(), mdp.start(), mdp.gamma(), mdp.terminal_states());
}

FiniteMdp MdpFromState(const py::tuple& state) {
  if (state.size() != 5) throw std::invalid_argument("a pickled FiniteMdp has 5 fields");
  const auto costs = state[1].cast<Matrix>();
  std::vector<FiniteMdp::Transitions> transitions;
  for (const py::handle action : state[0].cast<py::list>()) {
    const auto [rows, columns, values] = action.cast<
        std::tuple<std::vector<Eigen::Index>, std::vector<Eigen::Index>, std::vector<double>>>();
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t k = 0; k < values.size(); ++k)
      entries.emplace_back(rows[k], columns[k], values[k]);
    FiniteMdp::Transitions P(costs.rows(), costs.rows());
    P.setFromTriplets(entries.begin(), entries.end());
    transitions.push_back(std::move(P));
  }
  return FiniteMdp(std::move(transitions), costs, state[2].cast<Vector>(), state[3].cast<double>(),
                   state[4].cast<std::vector<Eigen::Index>>());
}

// A path as Python gives it (str, bytes, pathlib.Path: os.fsdecode), refused as open() refuses
// one that names nothing: FileNotFoundError with errno ENOENT and the path.
std::string ExistingPath(const py::object& path) {
  const std::string text = py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
  std::error_code error;
  if (!std::filesystem::exists(text, error) && !error) {
    errno = ENOENT;
    PyErr_SetFromErrnoWithFilenameObject(PyExc_OSError, path.ptr());
    throw py::error_already_set();
  }
  return text;
}

std::string SystemFileText(const LinearQuadraticSystem& system, double sigma_min) {
  std::ostringstream out;
  WriteSystemFile(out, system, sigma_min);
  return out.str();
}

std::string MdpFileText(const FiniteMdp& mdp, const GibbsPolicy& policy) {
  std::ostringstream out;
  WriteMdpFile(out, mdp, policy);
  return out.str();
}

void BindLqModel(py::module_& m) {
  py::class_<LinearQuadraticSystem>(
      m, "LqSystem",
      "x_{t+1} = A x_t + B u_t + w_t, w_t ~ N(0, SigmaT), x_0 ~ N(mu0, Sigma0),\n"
      "cost c(x, u) = x'Qx + u'Ru, discount gamma in (0, 1]. Immutable.")
      .def(py::init<Matrix, Matrix, Matrix, Matrix, Matrix, Matrix, Vector, double>(), py::arg("A"),
           py::arg("B"), py::arg("Q"), py::arg("R"), py::arg("Sigma0"), py::arg("SigmaT"),
           py::arg("mu0"), py::arg("gamma"),
           "Raises ValueError naming the field and the rule (sizes, finite entries, Q, Sigma0 and "
           "SigmaT positive semi-definite, R positive definite, gamma in (0, 1]).")
      .def_property_readonly("A", &LinearQuadraticSystem::A)
      .def_property_readonly("B", &LinearQuadraticSystem::B)
      .def_property_readonly("Q", &LinearQuadraticSystem::Q)
      .def_property_readonly("R", &LinearQuadraticSystem::R)
      .def_property_readonly("Sigma0", &LinearQuadraticSystem::Sigma0)
      .def_property_readonly("SigmaT", &LinearQuadraticSystem::SigmaT)
      .def_property_readonly("mu0", &LinearQuadraticSystem::mu0)
      .def_property_readonly("gamma", &LinearQuadraticSystem::gamma)
      .def_property_readonly("state_dim", &LinearQuadraticSystem::state_dim)
      .def_property_readonly("action_dim", &LinearQuadraticSystem::action_dim)
      .def("cost", &SystemCost, py::arg("x"), py::arg("u"), "x'Qx + u'Ru.")
      .def("with_gamma", &LinearQuadraticSystem::WithGamma, py::arg("gamma"))
      .def("with_transition_noise", &LinearQuadraticSystem::WithTransitionNoise, py::arg("SigmaT"))
      .def(py::pickle(
          [](const LinearQuadraticSystem& s) {
            return py::make_tuple(s.A(), s.B(), s.Q(), s.R(), s.Sigma0(), s.SigmaT(), s.mu0(),
                                  s.gamma());
          },
          [](const py::tuple& t) {
            if (t.size() != 8) throw std::invalid_argument("a pickled LqSystem has 8 fields");
            return LinearQuadraticSystem(
                t[0].cast<Matrix>(), t[1].cast<Matrix>(), t[2].cast<Matrix>(), t[3].cast<Matrix>(),
                t[4].cast<Matrix>(), t[5].cast<Matrix>(), t[6].cast<Vector>(), t[7].cast<double>());
          }))
      .def("__repr__", [](const LinearQuadraticSystem& s) {
        return "<natgrad.LqSystem: n = " + std::to_string(s.state_dim()) +
               ", m = " + std::to_string(s.action_dim()) + ", gamma = " + FormatNumber(s.gamma()) +
               ">";
      });

  m.def("cart_pole", &CartPole, py::arg("gamma") = kCartPoleDefaultGamma,
        "The paper's cart-pole (section 4.1) linearised at 60 Hz: state (x, x', alpha, alpha').");
  m.attr("PAPER_SIGMA_MIN") = kPaperSigmaMin;

  py::class_<GaussianLinearPolicy>(
      m, "GaussianLinearPolicy",
      "u ~ N(Kx, diag(sigma^2)), sigma = sigma_min + 1/(1 + exp(eta)); theta = [vec K "
      "(row-major); eta].")
      .def(py::init<Matrix, Vector, double>(), py::arg("K"), py::arg("eta"), py::arg("sigma_min"))
      .def_static("from_theta", &GaussianLinearPolicy::FromTheta, py::arg("theta"),
                  py::arg("state_dim"), py::arg("action_dim"), py::arg("sigma_min"))
      .def_property_readonly("theta", &GaussianLinearPolicy::Theta)
      .def_property_readonly("K", &GaussianLinearPolicy::K)
      .def_property_readonly("eta", &GaussianLinearPolicy::eta)
      .def_property_readonly("sigma", &GaussianLinearPolicy::Sigma)
      .def_property_readonly("sigma_min", &GaussianLinearPolicy::sigma_min)
      .def_property_readonly("parameter_count", &GaussianLinearPolicy::ParameterCount)
      .def_property_readonly("state_dim", &GaussianLinearPolicy::state_dim)
      .def_property_readonly("action_dim", &GaussianLinearPolicy::action_dim)
      .def("mean", &GaussianLinearPolicy::Mean, py::arg("x"), "Kx.")
      .def("log_density", &GaussianLinearPolicy::LogDensity, py::arg("x"), py::arg("u"),
           "log pi(u|x), with the -(m/2) log 2 pi constant.")
      .def("score", &GaussianLinearPolicy::Score, py::arg("x"), py::arg("u"),
           "grad_theta log pi(u|x): e_i x_j / sigma_i^2 for K_ij, (e_i^2/sigma_i^3 - "
           "1/sigma_i) sigma_i' for eta_i, e = u - Kx.")
      .def("point_fisher", &GaussianLinearPolicy::PointFisher, py::arg("x"),
           "F(theta, x) of eq. 19: blocks xx'/sigma_i^2 and 2 (sigma_i'/sigma_i)^2.")
      .def(py::pickle(
          [](const GaussianLinearPolicy& p) {
            return py::make_tuple(p.K(), p.eta(), p.sigma_min());
          },
          [](const py::tuple& t) {
            if (t.size() != 3) {
              throw std::invalid_argument("a pickled GaussianLinearPolicy has 3 fields");
            }
            return GaussianLinearPolicy(t[0].cast<Matrix>(), t[1].cast<Vector>(),
                                        t[2].cast<double>());
          }))
      .def("__repr__", [](const GaussianLinearPolicy& p) {
        return "<natgrad.GaussianLinearPolicy: n = " + std::to_string(p.state_dim()) +
               ", m = " + std::to_string(p.action_dim()) +
               ", sigma_min = " + FormatNumber(p.sigma_min()) +
               ", theta = " + FormatMatrix(p.Theta().transpose()) + ">";
      });
  py::class_<ParameterisedGaussianPolicy>(
      m, "ParameterisedGaussianPolicy",
      "u ~ N(K x, Sigma) in a parameterisation of your own, theta -> (K(theta), Sigma(theta)), "
      "given at one theta by\nK (m x n), Sigma (m x m, positive definite), the gain Jacobian "
      "dvecK/dtheta (m*n x d, vec row-major)\nand the covariance derivatives dSigma/dtheta "
      "(d x m x m). natgrad.gaussian_policy_from_torch builds one by autograd.")
      .def(
          py::init([](Matrix K, Matrix covariance, Matrix gain_jacobian,
                      const py::array_t<double, py::array::c_style | py::array::forcecast>&
                          derivatives) {
            if (derivatives.ndim() != 3) {
              throw std::invalid_argument(
                  "covariance_derivatives must have 3 dimensions (d, m, m), got " +
                  std::to_string(derivatives.ndim()));
            }
            const auto d = static_cast<Eigen::Index>(derivatives.shape(0));
            const auto rows = static_cast<Eigen::Index>(derivatives.shape(1));
            const auto cols = static_cast<Eigen::Index>(derivatives.shape(2));
            std::vector<Matrix> S;
            for (Eigen::Index p = 0; p < d; ++p) {
              S.emplace_back(
                  Eigen::Map<
                      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
                      derivatives.data(p, 0, 0), rows, cols));
            }
            return ParameterisedGaussianPolicy(std::move(K), std::move(covariance),
                                               std::move(gain_jacobian), std::move(S));
          }),
          py::arg("K"), py::arg("covariance"), py::arg("gain_jacobian"),
          py::arg("covariance_derivatives"),
          "Raises ValueError naming the argument and the rule (shapes, symmetry, a positive "
          "definite Sigma).")
      .def_property_readonly("K", &ParameterisedGaussianPolicy::K)
      .def_property_readonly("covariance", &ParameterisedGaussianPolicy::Covariance)
      .def_property_readonly("gain_jacobian", &ParameterisedGaussianPolicy::GainJacobian)
      .def_property_readonly("parameter_count", &ParameterisedGaussianPolicy::ParameterCount)
      .def_property_readonly("state_dim", &ParameterisedGaussianPolicy::state_dim)
      .def_property_readonly("action_dim", &ParameterisedGaussianPolicy::action_dim)
      .def("restricted", &ParameterisedGaussianPolicy::Restricted, py::arg("free"),
           "The same policy with only theta[free] left to vary (in the order given).")
      .def("mean", &ParameterisedGaussianPolicy::Mean, py::arg("x"), "Kx.")
      .def("log_density", &ParameterisedGaussianPolicy::LogDensity, py::arg("x"), py::arg("u"),
           "log pi(u|x), with the -(m/2) log 2 pi constant.")
      .def("score", &ParameterisedGaussianPolicy::Score, py::arg("x"), py::arg("u"),
           "grad_theta log pi(u|x) by the chain rule.")
      .def(
          "point_fisher",
          [](const ParameterisedGaussianPolicy& p, const Vector& x) {
            RequireLength("x", x.size(), p.state_dim());
            return p.StateMomentFisher(x * x.transpose(), 1.0);
          },
          py::arg("x"), "F(theta, x) of eq. 19.");

  py::class_<GaussianParameterisation>(
      m, "GaussianParameterisation",
      "theta = [vec K (row-major); the covariance's parameters] for covariance = 'fixed' (Sigma "
      "given), 'std' (sigma),\n'log_std', 'softplus_std', 'logistic_std' (natgrad's sigma_min + "
      "1/(1 + exp(eta))) or 'cholesky' (L row by row, Sigma = LL').")
      .def(py::init([](Eigen::Index state_dim, Eigen::Index action_dim,
                       const std::string& covariance, std::optional<Matrix> fixed_covariance,
                       double sigma_min) {
             return GaussianParameterisation{state_dim, action_dim,
                                             ParseCovarianceParameters(covariance),
                                             fixed_covariance.value_or(Matrix()), sigma_min};
           }),
           py::arg("state_dim"), py::arg("action_dim"), py::arg("covariance"),
           py::arg("fixed_covariance") = py::none(), py::arg("sigma_min") = 0.0)
      .def_property_readonly("parameter_count", &GaussianParameterisation::ParameterCount)
      .def("at", &GaussianParameterisation::At, py::arg("theta"),
           "The ParameterisedGaussianPolicy at theta.");
  m.def("parameterised", &Parameterised, py::arg("policy"),
        "natgrad's GaussianLinearPolicy as a ParameterisedGaussianPolicy (the same pi, score and "
        "Fisher matrix).");
  m.def("cart_pole_centre_policy", &CartPoleCentrePolicy,
        "The paper's cart-pole policy theta = (10, 15, -90, -25, 0), sigma_min = 0.1.");

  m.def(
      "read_system_file",
      [](const py::object& path) {
        SystemFile file = ReadSystemFile(ExistingPath(path));
        return std::make_pair(file.system, file.sigma_min);
      },
      py::arg("path"),
      "(system, sigma_min) of an LQ system file (docs/system-file.md); path a str or "
      "os.PathLike.\nFileNotFoundError if it names nothing, ValueError naming the field and the "
      "rule for a bad file.");
  m.def("system_file_text", &SystemFileText, py::arg("system"), py::arg("sigma_min"),
        "The system file that read_system_file takes back bit for bit.");
}

void BindMdpModel(py::module_& m) {
  py::class_<FiniteMdp>(m, "FiniteMdp",
                        "States s < S, actions a < A, P(s'|s, a), costs c(s, a), start "
                        "distribution p(s_0), discount gamma in (0, 1). Immutable.")
      .def(py::init([](const CArray& transitions, Matrix costs, Vector start, double gamma,
                       std::vector<Eigen::Index> terminal) {
             return FiniteMdp(SparseTransitions(transitions), std::move(costs), std::move(start),
                              gamma, std::move(terminal));
           }),
           py::arg("transitions"), py::arg("costs"), py::arg("start"), py::arg("gamma"),
           py::arg("terminal") = std::vector<Eigen::Index>{},
           "transitions[a, s, s'] = P(s'|s, a) (stored sparse), costs of shape (S, A).\n"
           "terminal: states that end an episode on arrival (absorbing at zero cost: "
           "P(s|s, a) = 1, c(s, a) = 0).\n"
           "Raises ValueError naming the field and the rule (rows summing to 1, sizes, gamma, "
           "terminal states).")
      .def_property_readonly("state_count", &FiniteMdp::state_count)
      .def_property_readonly("action_count", &FiniteMdp::action_count)
      .def_property_readonly("costs", &FiniteMdp::costs)
      .def_property_readonly("start", &FiniteMdp::start)
      .def_property_readonly("gamma", &FiniteMdp::gamma)
      .def_property_readonly("terminal_states", &FiniteMdp::terminal_states)
      .def("transition", &DenseTransition, py::arg("action"), "P(.|., a) as a dense S x S array.")
      .def(py::pickle(&MdpState, &MdpFromState))
      .def("__repr__", [](const FiniteMdp& mdp) {
        std::string terminal;
        for (const Eigen::Index s : mdp.terminal_states()) {
          terminal += (terminal.empty() ? "" : ", ") + std::to_string(s);
        }
        return "<natgrad.FiniteMdp: " + std::to_string(mdp.state_count()) + " states, " +
               std::to_string(mdp.action_count()) +
               " actions, gamma = " + FormatNumber(mdp.gamma()) +
               (terminal.empty() ? std::string() : ", terminal [" + terminal + "]") + ">";
      });

  py::class_<MdpPolicy, PythonMdpPolicy, std::shared_ptr<MdpPolicy>>(
      m, "MdpPolicy",
      "A differentiable policy pi_theta(a|s) on a finite MDP, in any parameterisation: what the "
      "references, the sampler and the verdicts ask of it.\n"
      "Subclass it in Python to evaluate a policy on demand, state by state: call\n"
      "MdpPolicy.__init__(self, states, actions, parameters) and define probabilities(state) "
      "-> (A,) and\nscores(state) -> (d, A), column a = grad_theta log pi(a|s). natgrad calls "
      "them whenever it needs a state\n(the references once or N + 1 times a state, the "
      "sampler at every step).")
      .def(py::init<Eigen::Index, Eigen::Index, Eigen::Index>(), py::arg("states"),
           py::arg("actions"), py::arg("parameters"))
      .def_property_readonly("parameter_count", &MdpPolicy::ParameterCount)
      .def_property_readonly("state_count", &MdpPolicy::state_count)
      .def_property_readonly("action_count", &MdpPolicy::action_count)
      .def("probabilities", &PolicyProbabilities, py::arg("state"), "pi(.|s).")
      .def("scores", &PolicyScores, py::arg("state"), "d x A: column a = grad_theta log pi(a|s).")
      .def("score", &PolicyScore, py::arg("state"), py::arg("action"));

  py::class_<GibbsPolicy, MdpPolicy, std::shared_ptr<GibbsPolicy>>(
      m, "GibbsPolicy",
      "pi(a|s) proportional to exp(theta' phi(s, a)); row s*A + a of features "
      "is phi(s, a). Score: phi(s, a) - sum_b pi(b|s) phi(s, b).")
      .def(py::init<Eigen::Index, Eigen::Index, Matrix, Vector>(), py::arg("states"),
           py::arg("actions"), py::arg("features"), py::arg("theta"))
      .def_property_readonly("theta", &GibbsPolicy::theta)
      .def_property_readonly("features", &GibbsPolicy::features)
      .def("with_theta", &GibbsPolicy::WithTheta, py::arg("theta"))
      .def(py::pickle(
          [](const GibbsPolicy& p) {
            return py::make_tuple(p.state_count(), p.action_count(), p.features(), p.theta());
          },
          [](const py::tuple& t) {
            if (t.size() != 4) throw std::invalid_argument("a pickled GibbsPolicy has 4 fields");
            return GibbsPolicy(t[0].cast<Eigen::Index>(), t[1].cast<Eigen::Index>(),
                               t[2].cast<Matrix>(), t[3].cast<Vector>());
          }))
      .def("__repr__", [](const GibbsPolicy& p) {
        return "<natgrad.GibbsPolicy: " + std::to_string(p.state_count()) + " states, " +
               std::to_string(p.action_count()) +
               " actions, theta = " + FormatMatrix(p.theta().transpose()) + ">";
      });

  py::class_<TabularMdpPolicy, MdpPolicy, std::shared_ptr<TabularMdpPolicy>>(
      m, "TabularMdpPolicy",
      "Any policy by its numbers at one theta: probabilities[s, a] = pi(a|s) and "
      "jacobian[s, a, p] = d pi(a|s) / d theta_p (a table, a neural network: "
      "natgrad.autograd.mdp_policy reads a PyTorch module). Scores: grad pi / pi.")
      .def(py::init(&TabularPolicy), py::arg("probabilities"), py::arg("jacobian"),
           "Raises ValueError naming the entry and the rule: rows of pi >= 0 summing to 1, "
           "gradients summing to 0 over the actions, zero gradient where pi = 0.")
      .def_property_readonly("probabilities_table", &TabularMdpPolicy::probabilities)
      .def_property_readonly("jacobian_rows", &TabularMdpPolicy::jacobian,
                             "(S*A) x d: row s*A + a = grad_theta pi(a|s).");
  m.def("tabulate", &Tabulate, py::arg("policy"),
        "The numbers of any MdpPolicy at its theta, as a TabularMdpPolicy.");
  m.def(
      "restricted_mdp_policy",
      [](py::object policy, std::vector<Eigen::Index> free) {
        return std::const_pointer_cast<MdpPolicy>(
            Restricted(HeldPolicy(std::move(policy)), std::move(free)));
      },
      py::arg("policy"), py::arg("free"),
      "The same policy with only theta[free] (in that order) left to vary, the rest frozen.");

  m.def(
      "read_mdp_file",
      [](const py::object& path) {
        MdpFile file = ReadMdpFile(ExistingPath(path));
        return std::make_pair(file.mdp, file.policy);
      },
      py::arg("path"),
      "(mdp, policy) of a finite-MDP file (docs/mdp-file.md); path a str or os.PathLike.\n"
      "FileNotFoundError if it names nothing, ValueError naming the field and the rule for a "
      "bad file.");
  m.def("mdp_file_text", &MdpFileText, py::arg("mdp"), py::arg("policy"),
        "The MDP file that read_mdp_file takes back bit for bit.");
}

}  // namespace

void BindModel(py::module_& m) {
  BindLqModel(m);
  BindMdpModel(m);
}

}  // namespace natgrad::python
