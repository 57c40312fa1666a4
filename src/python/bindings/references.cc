// The closed forms in Python (reference/, docs/derivations.md): every estimator's target.
#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "real_arrays.h"

namespace py = pybind11;

namespace natgrad::python {
namespace {

using reference::DiscountedLqReference;
using reference::EpisodicMdpReference;
using reference::FiniteHorizonLqReference;
using reference::FiniteMdpReference;
using reference::RiccatiSolution;
using Vector = Eigen::VectorXd;

// Q^π and A^π multiply by A and B before any check of their own: sizes first.
void RequireStateAction(const DiscountedLqReference& ref, const Vector& x, const Vector& u) {
  const Eigen::Index n = ref.P().rows(), m = ref.system().action_dim();
  if (x.size() != n || u.size() != m) {
    throw std::invalid_argument("(x, u) must have lengths (" + std::to_string(n) + ", " +
                                std::to_string(m) + "), got (" + std::to_string(x.size()) + ", " +
                                std::to_string(u.size()) + ")");
  }
}

void BindLqReferences(py::module_& m) {
  py::class_<DiscountedLqReference>(
      m, "DiscountedLqReference",
      "Infinite horizon, gamma < 1: V(x) = x'Px + c, J = mu0'P mu0 + tr(P Sigma0) + c (total "
      "discounted cost),\ngrad_K J = 2(RK + gamma B'P A_K) S, F of eq. 18 over the normalised "
      "d^pi, natural gradient F^-1 grad J (eq. 20),\ncompatible weights w = (1 - gamma) F^-1 "
      "grad J (eq. 13-17).")
      .def(py::init<const LinearQuadraticSystem&, const ParameterisedGaussianPolicy&>(),
           py::arg("system"), py::arg("policy"), "The same in the policy's own theta.")
      .def(py::init<const LinearQuadraticSystem&, const GaussianLinearPolicy&>(), py::arg("system"),
           py::arg("policy"),
           "Raises ValueError for gamma = 1 or an unstable closed loop (sqrt(gamma) rho(A + BK) "
           ">= 1).")
      .def_property_readonly("J", &DiscountedLqReference::J)
      .def_property_readonly("gradient", &DiscountedLqReference::Gradient)
      .def_property_readonly("fisher", &DiscountedLqReference::Fisher)
      .def_property_readonly("natural_gradient", &DiscountedLqReference::NaturalGradient)
      .def_property_readonly("compatible_weights", &DiscountedLqReference::CompatibleWeights)
      .def_property_readonly("P", &DiscountedLqReference::P)
      .def_property_readonly("value_constant", &DiscountedLqReference::value_constant)
      .def_property_readonly("state_mean", &DiscountedLqReference::StateMean,
                             "E_{d^pi}[x] = (1 - gamma)(I - gamma A_K)^-1 mu0.")
      .def_property_readonly("state_second_moment", &DiscountedLqReference::StateSecondMoment)
      .def_property_readonly("discounted_radius", &DiscountedLqReference::discounted_radius)
      .def("V", &DiscountedLqReference::V, py::arg("x"), "V^pi(x) (eq. 2).")
      .def(
          "Q",
          [](const DiscountedLqReference& ref, const Vector& x, const Vector& u) {
            RequireStateAction(ref, x, u);
            return ref.Q(x, u);
          },
          py::arg("x"), py::arg("u"), "Q^pi(x, u) (eq. 1, 3).")
      .def(
          "A",
          [](const DiscountedLqReference& ref, const Vector& x, const Vector& u) {
            RequireStateAction(ref, x, u);
            return ref.A(x, u);
          },
          py::arg("x"), py::arg("u"), "A^pi(x, u) = Q^pi(x, u) - V^pi(x) (eq. 14).");

  py::class_<FiniteHorizonLqReference>(
      m, "FiniteHorizonLqReference",
      "Episodes of costs c_0 ... c_N: J_N = E[sum_t gamma^t c_t], grad J_N, the trajectory's "
      "Fisher F_N = sum_t E[F(theta, x_t)],\nF_N^-1 grad J_N, and the limit of Table 2's eNAC "
      "w (equal to F_N^-1 grad J_N when gamma = 1).")
      .def(py::init<const LinearQuadraticSystem&, const GaussianLinearPolicy&, int>(),
           py::arg("system"), py::arg("policy"), py::arg("horizon"))
      .def(py::init<const LinearQuadraticSystem&, const ParameterisedGaussianPolicy&, int>(),
           py::arg("system"), py::arg("policy"), py::arg("horizon"),
           "The same in the policy's own theta.")
      .def_property_readonly("horizon", &FiniteHorizonLqReference::horizon)
      .def_property_readonly("J", &FiniteHorizonLqReference::J)
      .def_property_readonly("gradient", &FiniteHorizonLqReference::Gradient)
      .def_property_readonly("fisher", &FiniteHorizonLqReference::Fisher)
      .def_property_readonly("natural_gradient", &FiniteHorizonLqReference::NaturalGradient)
      .def_property_readonly("episodic_nac_limit", &FiniteHorizonLqReference::EpisodicNacLimit)
      .def_property_readonly("episodic_nac_fisher", &FiniteHorizonLqReference::EpisodicNacFisher,
                             "E[psi psi'] = sum_t gamma^2t F_t, psi = sum_t gamma^t grad log pi_t.")
      .def_property_readonly("episodic_nac_gradient",
                             &FiniteHorizonLqReference::EpisodicNacGradient,
                             "E[psi sum_t gamma^t c_t].")
      .def_property_readonly("P", &FiniteHorizonLqReference::P0,
                             "Cost-to-go at t = 0: V_0(x) = x'Px + value_constant.")
      .def_property_readonly("value_constant", &FiniteHorizonLqReference::value_constant0)
      .def_property_readonly("summed_state_moment", &FiniteHorizonLqReference::SummedStateMoment);

  py::class_<RiccatiSolution>(m, "RiccatiSolution")
      .def_readonly("P", &RiccatiSolution::P)
      .def_readonly("K", &RiccatiSolution::K, "The optimal gain K* (u = K* x).")
      .def_readonly("closed_loop_radius", &RiccatiSolution::closed_loop_radius)
      .def_readonly("relative_residual", &RiccatiSolution::relative_residual);
  m.def("solve_discounted_riccati", &reference::SolveDiscountedRiccati, py::arg("system"),
        "P = Q + gamma A'PA - gamma^2 A'PB (R + gamma B'PB)^-1 B'PA, K* = -gamma (R + gamma "
        "B'PB)^-1 B'PA.");
  m.def("discounted_cost", &reference::DiscountedCost, py::arg("system"), py::arg("K"),
        py::arg("sigma"), "J(K, sigma) for an exploration sigma given directly.");
}

void BindMdpReferences(py::module_& m) {
  py::class_<FiniteMdpReference>(
      m, "FiniteMdpReference",
      "Discounted, by sparse LU: V = (I - gamma P_pi)^-1 c_pi, Q(s, a) = c(s, a) + gamma (P_a "
      "V)(s), J = p0'V,\ngrad J (eq. 12), F over the normalised d^pi (eq. 18), F^-1 grad J, w = "
      "(1 - gamma) F^-1 grad J.")
      .def(py::init<const FiniteMdp&, const MdpPolicy&>(), py::arg("mdp"), py::arg("policy"))
      .def_property_readonly("J", &FiniteMdpReference::J)
      .def_property_readonly("V", &FiniteMdpReference::V)
      .def_property_readonly("Q", &FiniteMdpReference::Q)
      .def_property_readonly(
          "A",
          [](const FiniteMdpReference& ref) -> Eigen::MatrixXd {
            return ref.Q().colwise() - ref.V();
          },
          "A(s, a) = Q(s, a) - V(s) (eq. 14).")
      .def_property_readonly("state_distribution", &FiniteMdpReference::StateDistribution)
      .def_property_readonly("gradient", &FiniteMdpReference::Gradient)
      .def_property_readonly("fisher", &FiniteMdpReference::Fisher)
      .def_property_readonly("natural_gradient", &FiniteMdpReference::NaturalGradient)
      .def_property_readonly("compatible_weights", &FiniteMdpReference::CompatibleWeights);

  py::class_<EpisodicMdpReference>(
      m, "EpisodicMdpReference",
      "Episodes of costs c_0 ... c_N on a finite MDP: J_N, grad J_N, F_N, F_N^-1 grad J_N and "
      "eNAC's limit.")
      .def(py::init<const FiniteMdp&, const MdpPolicy&, int>(), py::arg("mdp"), py::arg("policy"),
           py::arg("horizon"))
      .def_property_readonly("J", &EpisodicMdpReference::J)
      .def_property_readonly("gradient", &EpisodicMdpReference::Gradient)
      .def_property_readonly("fisher", &EpisodicMdpReference::Fisher)
      .def_property_readonly("natural_gradient", &EpisodicMdpReference::NaturalGradient)
      .def_property_readonly("episodic_nac_limit", &EpisodicMdpReference::EpisodicNacLimit)
      .def_property_readonly("episodic_nac_fisher", &EpisodicMdpReference::EpisodicNacFisher)
      .def_property_readonly("episodic_nac_gradient", &EpisodicMdpReference::EpisodicNacGradient);
}

}  // namespace

void BindReferences(py::module_& m) {
  BindLqReferences(m);
  BindMdpReferences(m);
}

}  // namespace natgrad::python
