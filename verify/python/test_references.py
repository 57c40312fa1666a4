"""The Python references: equal to the natgrad program's JSON (the same closed forms reached
through the bindings: argument order, theta's layout, row-major arrays) to 1e-12 on generated
problems, and checked against routes of their own in NumPy (dense solves, finite differences,
the Riccati equation's residual, E_u[Q(x, u)] = V(x))."""
import errno
import json
import pathlib

import numpy as np
import pytest
from hypothesis import given, settings

import natgrad
from conftest import reference_json, run_reference
from natgrad.strategies import lq_cases, mdp_cases

# Equal up to the last bits: both sides run one C++ code; 1e-12 leaves room for nothing else
# than the shortest round-trip printing of the JSON, which is exact.
BINDING_TOLERANCE = 1e-12


def assert_close(actual, expected, tolerance=BINDING_TOLERANCE):
    actual, expected = np.asarray(actual, dtype=float), np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape
    scale = max(1.0, np.max(np.abs(expected), initial=0.0))
    assert np.max(np.abs(actual - expected), initial=0.0) <= tolerance * scale


def write_case(case, tmp_path):
    path = tmp_path / "case.json"
    path.write_text(case.file_text())
    return path


def test_cart_pole_equals_the_program():
    cli = reference_json("natgrad reference lq")
    ref = natgrad.DiscountedLqReference(natgrad.cart_pole(), natgrad.cart_pole_centre_policy())
    for key, value in [("J", ref.J), ("grad", ref.gradient), ("fisher", ref.fisher),
                       ("natural_gradient", ref.natural_gradient),
                       ("compatible_w", ref.compatible_weights), ("P", ref.P),
                       ("value_constant", ref.value_constant)]:
        assert_close(value, cli[key])
    riccati = natgrad.solve_discounted_riccati(natgrad.cart_pole())
    assert_close(riccati.K, cli["K_opt"])
    assert_close(natgrad.discounted_cost(natgrad.cart_pole(), riccati.K, [natgrad.PAPER_SIGMA_MIN]),
                 cli["J_opt"])


@settings(max_examples=30)
@given(case=lq_cases(max_state_dim=3))
def test_finite_horizon_lq_equals_the_program(case, tmp_path_factory):
    cli = reference_json(case.reference_command("case.json"),
                        write_case(case, tmp_path_factory.mktemp("lq")))
    ref = natgrad.FiniteHorizonLqReference(case.system, case.policy, case.horizon)
    assert_close(ref.J, cli["J"])
    assert_close(ref.gradient, cli["grad"])
    assert_close(ref.fisher, cli["fisher"])
    assert_close(ref.natural_gradient, cli["natural_gradient"])
    assert_close(ref.P, cli["P"])
    assert_close(case.policy.theta, cli["theta"])


@settings(max_examples=20)
@given(case=lq_cases(kind=natgrad.HorizonKind.DISCOUNTED, max_state_dim=3))
def test_discounted_lq_equals_the_program(case, tmp_path_factory):
    cli = reference_json(case.reference_command("case.json"),
                        write_case(case, tmp_path_factory.mktemp("lq")))
    ref = natgrad.DiscountedLqReference(case.system, case.policy)
    assert_close(ref.J, cli["J"])
    assert_close(ref.gradient, cli["grad"])
    assert_close(ref.fisher, cli["fisher"])
    assert_close(ref.compatible_weights, cli["compatible_w"])
    assert_close(ref.P, cli["P"])


@settings(max_examples=30)
@given(case=mdp_cases(kind=natgrad.HorizonKind.DISCOUNTED))
def test_finite_mdp_equals_the_program(case, tmp_path_factory):
    result = run_reference(case.reference_command("case.json"),
                           write_case(case, tmp_path_factory.mktemp("mdp")))
    ref = natgrad.FiniteMdpReference(case.mdp, case.policy)
    if result.returncode != 0:
        # A feature constant across some state's actions: F is singular, and both refuse the
        # natural gradient with one message (the program's names the field it could not compute).
        with pytest.raises(ValueError) as refusal:
            ref.natural_gradient
        assert result.stderr == f"natgrad: natural_gradient: {refusal.value}\n"
        return
    cli = json.loads(result.stdout)
    assert_close(ref.natural_gradient, cli["natural_gradient"])
    assert_close(ref.J, cli["J"])
    assert_close(ref.gradient, cli["grad"])
    assert_close(ref.fisher, cli["fisher"])
    assert_close(ref.V, cli["V"])
    assert_close(ref.state_distribution, cli["state_distribution"])


def dense_mdp_values(mdp, policy):
    """V, Q and J by a dense NumPy solve: V = (I - gamma P_pi)^-1 c_pi."""
    S, A = mdp.state_count, mdp.action_count
    pi = np.array([policy.probabilities(s) for s in range(S)])           # [S, A]
    P = np.array([mdp.transition(a) for a in range(A)])                  # [A, S, S]
    P_pi = np.einsum("sa,ast->st", pi, P)
    V = np.linalg.solve(np.eye(S) - mdp.gamma * P_pi, (pi * mdp.costs).sum(axis=1))
    Q = mdp.costs + mdp.gamma * np.einsum("ast,t->sa", P, V)
    return V, Q, mdp.start @ V


@settings(max_examples=30)
@given(case=mdp_cases(kind=natgrad.HorizonKind.DISCOUNTED))
def test_finite_mdp_against_dense_numpy(case):
    ref = natgrad.FiniteMdpReference(case.mdp, case.policy)
    V, Q, J = dense_mdp_values(case.mdp, case.policy)
    # Two LU factorisations of one well-conditioned system (gamma <= 0.95: cond <= 40).
    assert_close(ref.V, V, 1e-11)
    assert_close(ref.Q, Q, 1e-11)
    assert_close(ref.A, Q - V[:, None], 1e-11)
    assert_close(ref.J, J, 1e-11)


def richardson_difference(f, theta, h):
    """Central differences at h and h/2 combined to cancel the h^2 term: error O(h^4)."""
    def central(step):
        return np.array([(f(theta + step * e) - f(theta - step * e)) / (2 * step)
                         for e in np.eye(len(theta))])
    return (4 * central(h / 2) - central(h)) / 3


@settings(max_examples=20)
@given(case=lq_cases(max_state_dim=3))
def test_lq_gradient_against_finite_differences(case):
    theta = case.policy.theta
    grad = natgrad.FiniteHorizonLqReference(case.system, case.policy, case.horizon).gradient
    fd = richardson_difference(case.cost, theta, 1e-4)
    # Truncation O(h^4) times J_N's fifth derivatives (J_N is a polynomial of degree 2(N + 1)
    # in K: seen up to 1e-9 at |grad J_N| = 2e3) plus round-off ~ eps |J_N| / h = 1e-12 |J_N|:
    # 1e-7 of |grad J_N| + |J_N| leaves a factor > 100 on the worst case seen.
    assert np.max(np.abs(fd - grad)) <= 1e-7 * (np.max(np.abs(grad)) + abs(case.cost(theta)))


@settings(max_examples=20)
@given(case=lq_cases(kind=natgrad.HorizonKind.DISCOUNTED, max_state_dim=3))
def test_value_functions_are_consistent(case):
    """E_u[Q(x, u)] = V(x): Q is quadratic in u with Hessian R + gamma B'PB, so
    E_u[Q(x, u)] = Q(x, Kx) + sum_i sigma_i^2 (R + gamma B'PB)_ii; and E_u[A(x, u)] = 0."""
    system, policy = case.system, case.policy
    ref = natgrad.DiscountedLqReference(system, policy)
    H = system.R + system.gamma * system.B.T @ ref.P @ system.B
    for x in [system.mu0, np.ones(system.state_dim)]:
        mean_u = policy.mean(x)
        expected_q = ref.Q(x, mean_u) + np.sum(policy.sigma**2 * np.diag(H))
        assert_close(expected_q, ref.V(x), 1e-10)
        assert_close(ref.A(x, mean_u) + np.sum(policy.sigma**2 * np.diag(H)), 0.0, 1e-10)


def test_riccati_solution_satisfies_its_equation():
    system = natgrad.cart_pole()
    A, B, Q, R, g = system.A, system.B, system.Q, system.R, system.gamma
    sol = natgrad.solve_discounted_riccati(system)
    P = sol.P
    G = R + g * B.T @ P @ B
    residual = Q + g * A.T @ P @ A - g**2 * A.T @ P @ B @ np.linalg.solve(G, B.T @ P @ A) - P
    assert np.linalg.norm(residual) <= 1e-9 * np.linalg.norm(P)
    assert_close(sol.K, -g * np.linalg.solve(G, B.T @ P @ A), 1e-9)


def test_reaching_reference_is_the_quadratic_it_states():
    task = natgrad.ReachingTask.unit_reach()
    ref = task.reference()
    w0, w1 = np.zeros(task.weight_count), np.linspace(-1, 1, task.weight_count)
    # J is quadratic with Hessian H: J(w1) - J(w0) = grad J(w0)'d + d'Hd/2, d = w1 - w0.
    d = w1 - w0
    assert_close(ref.J(w1) - ref.J(w0), ref.gradient(w0) @ d + d @ ref.hessian @ d / 2, 1e-9)
    assert_close(ref.gradient(ref.minimiser), np.zeros(task.weight_count), 1e-9)
    assert_close(ref.fisher @ ref.natural_gradient(w1), ref.gradient(w1), 1e-9)


def test_bad_input_raises_value_error_with_the_library_message():
    with pytest.raises(ValueError, match=r"gamma must lie in \(0, 1\], got 1.5"):
        natgrad.cart_pole().with_gamma(1.5)
    with pytest.raises(ValueError, match="x must have length 4, got 2"):
        natgrad.DiscountedLqReference(natgrad.cart_pole(),
                                      natgrad.cart_pole_centre_policy()).V([1.0, 2.0])
    with pytest.raises(ValueError, match=r"\(x, u\) must have lengths \(4, 1\), got \(4, 2\)"):
        natgrad.DiscountedLqReference(natgrad.cart_pole(),
                                      natgrad.cart_pole_centre_policy()).Q(np.zeros(4), [1, 2])
    with pytest.raises(ValueError, match=r"transitions: must be an array of shape \(A, S, S\)"):
        natgrad.FiniteMdp(np.ones((2, 2)), np.ones((2, 2)), [0.5, 0.5], 0.9)
    with pytest.raises(ValueError, match="row 0"):
        natgrad.FiniteMdp(np.full((1, 2, 2), 0.4), np.ones((2, 1)), [0.5, 0.5], 0.9)
    with pytest.raises(FileNotFoundError) as missing:
        natgrad.read_system_file("/nonexistent/system.json")
    assert missing.value.errno == errno.ENOENT
    assert missing.value.filename == "/nonexistent/system.json"
    with pytest.raises(FileNotFoundError):
        natgrad.read_mdp_file(pathlib.Path("/nonexistent/mdp.json"))
    with pytest.raises(TypeError, match="os.PathLike"):
        natgrad.read_mdp_file(3)
