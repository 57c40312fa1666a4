"""The sampler check on a NumPy simulator of the model (the user's own, not natgrad's sampler):
its episodes pass, with the policy in either form; a transition noise 20 % too large and costs
reported one step late fail; on a finite MDP, costs one step late and a wrong start fail. The same simulator as a problem's own sampler: a NumPy GPOMDP on
its episodes passes, and fails on the late costs. delta = 10 % (25 % for the estimator),
alpha = 1e-4 each."""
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


def simulator(noise_scale=1.0, late_cost=False, with_actions=False):
    s, p = system(), policy()

    def draw(episodes, seed):
        rng = np.random.default_rng(seed)
        x = s.mu0 + rng.standard_normal((episodes, 2)) @ np.linalg.cholesky(s.Sigma0).T
        states, actions, costs = [], [], []
        for _ in range(HORIZON + 2):
            u = x @ p.K.T + p.sigma * rng.standard_normal((episodes, 2))
            states.append(x)
            actions.append(u)
            costs.append(np.einsum("ei,ij,ej->e", x, s.Q, x) + np.einsum("ei,ij,ej->e", u, s.R, u))
            noise = rng.standard_normal((episodes, 2)) @ np.linalg.cholesky(s.SigmaT).T
            x = x @ s.A.T + u @ s.B.T + noise_scale * noise
        first = 1 if late_cost else 0
        states = np.stack(states[:HORIZON + 1], axis=1)
        costs = np.stack(costs, axis=1)[:, first:first + HORIZON + 1]
        if with_actions:
            return {"states": states, "actions": np.stack(actions[:HORIZON + 1], axis=1),
                    "costs": costs}
        return states, costs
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


def gpomdp(batch):
    """GPOMDP without a baseline, scoring the raw episodes with natgrad's policy in NumPy:
    d/dK_ij = e_i x_j / sigma_i^2, d/deta_i = (e_i^2 / sigma_i^3 - 1 / sigma_i) sigma_i'."""
    p = policy()
    x, u = batch["states"], batch["actions"]
    e = u - x @ p.K.T
    sigma = p.sigma
    s = sigma - p.sigma_min  # 1 / (1 + exp(eta)), so sigma' = -s (1 - s)
    gain = (e / sigma ** 2)[..., :, None] * x[..., None, :]
    eta = (e ** 2 / sigma ** 3 - 1 / sigma) * (-s * (1 - s))
    scores = np.concatenate([gain.reshape(*e.shape[:2], -1), eta], axis=-1)
    discounted = batch["costs"] * system().gamma ** np.arange(HORIZON + 1)
    return np.einsum("etk,et->k", np.cumsum(scores, axis=1), discounted) / len(x)


@pytest.mark.large_sample
def test_an_estimator_on_the_users_own_episodes():
    problem = natgrad.Problem.finite_horizon_lq(system(), policy(), HORIZON)
    options = natgrad.VerdictOptions(relative_tolerance=0.25, seed=16, control_variates=True)
    own = problem.with_sampler(simulator(with_actions=True))
    assert set(own.sample(3, seed=2)) == {"states", "actions", "costs"}  # draw's own object
    good = natgrad.verify_unbiased(gpomdp, own, options)
    assert good.verdict == natgrad.Verdict.PASS, str(good)
    assert good.control_variates == []
    late = problem.with_sampler(simulator(late_cost=True, with_actions=True))
    assert natgrad.verify_unbiased(gpomdp, late, options).verdict == natgrad.Verdict.FAIL


def mdp_model():
    """Provenance: a 5-state chain moving forward with probability 0.8 (action 0) or 0.5
    (action 1), else staying (the last state absorbs), costs c(s, a) = s + 0.1 a, starts
    uniform on states 0 and 1, gamma 0.9; a Gibbs policy of default_rng(8)'s features."""
    P = np.zeros((2, 5, 5))
    for a, forward in enumerate((0.8, 0.5)):
        for s in range(5):
            P[a, s, min(s + 1, 4)] += forward
            P[a, s, s] += 1.0 - forward
    costs = np.arange(5.0)[:, None] + 0.1 * np.arange(2.0)[None, :]
    mdp = natgrad.FiniteMdp(P, costs, np.array([0.5, 0.5, 0.0, 0.0, 0.0]), 0.9)
    rng = np.random.default_rng(8)
    return mdp, natgrad.GibbsPolicy(5, 2, rng.standard_normal((10, 3)), rng.standard_normal(3))


def mdp_simulator(late_cost=False, start_in_zero=False):
    mdp, gibbs = mdp_model()
    pi = np.array([gibbs.probabilities(s) for s in range(5)])
    P = np.stack([mdp.transition(a) for a in range(2)])

    def draw(episodes, seed):
        rng = np.random.default_rng(seed)
        s = rng.choice(5, size=episodes, p=mdp.start)
        if start_in_zero:  # bug: every episode starts in state 0, not in 0 or 1
            s = np.zeros(episodes, dtype=int)
        states, costs = [], []
        for _ in range(HORIZON + 2):
            a = (rng.random(episodes) > pi[s, 0]).astype(int)
            states.append(s)
            costs.append(mdp.costs[s, a])
            u = rng.random(episodes)[:, None]
            s = (u > np.cumsum(P[a, s], axis=1)).sum(axis=1).clip(max=4)
        first = 1 if late_cost else 0
        return (np.stack(states[:HORIZON + 1], axis=1),
                np.stack(costs, axis=1)[:, first:first + HORIZON + 1])
    return draw


def test_an_mdp_simulators_own_episodes_pass_and_its_bugs_fail():
    mdp, gibbs = mdp_model()
    report = natgrad.verify_mdp_sampler(mdp_simulator(), mdp, gibbs, HORIZON, OPTIONS)
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    assert report.labels[-1] == "E[c_6]"
    for bug in (mdp_simulator(late_cost=True), mdp_simulator(start_in_zero=True)):
        report = natgrad.verify_mdp_sampler(bug, mdp, gibbs, HORIZON, OPTIONS)
        assert report.verdict == natgrad.Verdict.FAIL, str(report)
    with pytest.raises(ValueError, match=r"states of shape \(M, N \+ 1\)"):
        natgrad.verify_mdp_sampler(lambda m, seed: (np.zeros((m, 7, 1)), np.zeros((m, 7))), mdp,
                                   gibbs, HORIZON, OPTIONS)
