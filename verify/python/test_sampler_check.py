"""The sampler check on a NumPy simulator of the model (the user's own, not natgrad's sampler):
its episodes pass, with the policy in either form; a transition noise 20 % too large and costs
reported one step late fail. delta = 10 %, alpha = 1e-4 each."""
import numpy as np
import pytest

import natgrad

HORIZON = 6


def system():
    """Provenance: the C++ sampler check's system (verify/tests/verify/sampler_check_test.cc)."""
    A = np.array([[0.9, 0.2], [-0.1, 0.8]])
    B = np.array([[0.5, 0.0], [0.1, 0.4]])
    return natgrad.LqSystem(A, B, np.eye(2), np.diag([0.3, 0.2]), 0.01 * np.eye(2),
                            0.02 * np.eye(2), np.array([1.0, -0.5]), 0.95)


def policy():
    return natgrad.GaussianLinearPolicy(np.array([[-0.6, -0.2], [0.1, -0.5]]),
                                        np.array([1.0, 0.5]), 0.1)


def simulator(noise_scale=1.0, late_cost=False):
    s, p = system(), policy()

    def draw(episodes, seed):
        rng = np.random.default_rng(seed)
        x = s.mu0 + rng.standard_normal((episodes, 2)) @ np.linalg.cholesky(s.Sigma0).T
        states, costs = [], []
        for _ in range(HORIZON + 2):
            u = x @ p.K.T + p.sigma * rng.standard_normal((episodes, 2))
            states.append(x)
            costs.append(np.einsum("ei,ij,ej->e", x, s.Q, x) + np.einsum("ei,ij,ej->e", u, s.R, u))
            noise = rng.standard_normal((episodes, 2)) @ np.linalg.cholesky(s.SigmaT).T
            x = x @ s.A.T + u @ s.B.T + noise_scale * noise
        first = 1 if late_cost else 0
        return np.stack(states[:HORIZON + 1], axis=1), np.stack(costs, axis=1)[:, first:first + HORIZON + 1]
    return draw


OPTIONS = natgrad.VerdictOptions(relative_tolerance=0.1, seed=15)


@pytest.mark.parametrize("form", ["natgrad", "parameterised"])
def test_the_models_own_episodes_pass(form):
    p = policy() if form == "natgrad" else natgrad.parameterised(policy())
    report = natgrad.verify_lq_sampler(simulator(), system(), p, HORIZON, OPTIONS)
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    assert report.labels[-1] == "E[c_6]"


@pytest.mark.parametrize("bug", [dict(noise_scale=1.2), dict(late_cost=True)])
def test_simulator_bugs_fail(bug):
    report = natgrad.verify_lq_sampler(simulator(**bug), system(), policy(), HORIZON, OPTIONS)
    assert report.verdict == natgrad.Verdict.FAIL, str(report)


def test_a_sampler_of_the_wrong_shape_is_refused_by_name():
    with pytest.raises(ValueError, match="must return \\(states, costs\\)"):
        natgrad.verify_lq_sampler(lambda m, seed: None, system(), policy(), HORIZON, OPTIONS)
    with pytest.raises(ValueError, match="must have N \\+ 1 = 7 costs"):
        natgrad.verify_lq_sampler(lambda m, seed: (np.zeros((m, 7, 2)), np.zeros((m, 6))),
                                  system(), policy(), HORIZON, OPTIONS)
