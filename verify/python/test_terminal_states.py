"""Terminal states from Python: the model refuses a terminal state that is not absorbing at
zero cost; a batch pads episodes that ended early (lengths, the state kept, action -1, zero
scores and costs); a NumPy GPOMDP summed over the padded arrays passes the unbiasedness verdict
and one that lets ended episodes drop out of its baseline term fails; a Python simulator whose
ended episodes stay at their terminal state at no cost passes the sampler check."""
import numpy as np
import pytest

import natgrad

HORIZON = 10
OPTIONS = natgrad.VerdictOptions(relative_tolerance=0.25, seed=16)


def terminal_mdp(gamma=0.9, seed=5):
    """Provenance: NumPy's default_rng(seed); 6 states of which 4 and 5 are terminal, 2 actions,
    dense transitions, costs in [0, 1), a start spread over the non-terminal states."""
    rng = np.random.default_rng(seed)
    S, A = 6, 2
    P = rng.random((A, S, S)) + 0.1
    P /= P.sum(axis=2, keepdims=True)
    costs = rng.random((S, A))
    for s in (4, 5):
        P[:, s, :] = 0.0
        P[:, s, s] = 1.0
        costs[s] = 0.0
    start = np.array([0.4, 0.3, 0.2, 0.1, 0.0, 0.0])
    mdp = natgrad.FiniteMdp(P, costs, start, gamma, terminal=[5, 4])
    gibbs = natgrad.GibbsPolicy(S, A, rng.standard_normal((S * A, 3)), rng.standard_normal(3))
    return mdp, gibbs, P


def gpomdp(batch, drop_ended=False):
    """GPOMDP with the leave-one-out per-step, per-entry baseline, over the padded arrays; with
    drop_ended an ended episode's score sum is taken as 0 past its end (the bug)."""
    psi = np.cumsum(batch.scores, axis=1)  # [M, T, d]
    if drop_ended:
        running = np.arange(psi.shape[1])[None, :] < batch.lengths[:, None]
        psi = psi * running[:, :, None]
    costs = batch.discounted_costs[:, :, None]
    squares = psi ** 2
    numerator = (squares * costs).sum(axis=0) - squares * costs
    denominator = squares.sum(axis=0) - squares
    baseline = np.divide(numerator, denominator, out=np.zeros_like(numerator),
                         where=denominator > 0)
    return (psi * (costs - baseline)).sum(axis=1).mean(axis=0)


def test_a_terminal_state_must_be_absorbing_at_zero_cost():
    mdp, _, P = terminal_mdp()
    assert mdp.terminal_states == [4, 5]
    with pytest.raises(ValueError, match=r"terminal state 0 must be absorbing"):
        natgrad.FiniteMdp(P, mdp.costs, mdp.start, 0.9, terminal=[0])
    costs = mdp.costs.copy()
    costs[4, 1] = 2.0
    with pytest.raises(ValueError, match=r"costs\[4\]\[1\] = 2, need 0"):
        natgrad.FiniteMdp(P, costs, mdp.start, 0.9, terminal=[4])


def test_a_batch_pads_the_episodes_that_ended():
    mdp, gibbs, _ = terminal_mdp()
    batch = natgrad.Problem.episodic_mdp(mdp, gibbs, HORIZON).sample(200, seed=3)
    lengths = batch.lengths
    assert batch.scores.shape[:2] == batch.states.shape == (200, lengths.max())
    assert (lengths < HORIZON + 1).sum() > 100
    for e in np.flatnonzero(lengths < batch.states.shape[1]):
        T = lengths[e]
        assert batch.final_states[e] in (4, 5)
        assert (batch.states[e, T:] == batch.final_states[e]).all()
        assert (batch.actions[e, T:] == -1).all()
        assert not batch.scores[e, T:].any() and not batch.discounted_costs[e, T:].any()
        assert not batch.costs[e, T:].any()
        assert not np.isin(batch.states[e, :T], (4, 5)).any()


def test_a_gpomdp_over_the_padded_arrays_passes_and_one_dropping_ended_episodes_fails():
    mdp, gibbs, _ = terminal_mdp()
    problem = natgrad.Problem.episodic_mdp(mdp, gibbs, HORIZON)
    report = natgrad.verify_unbiased(gpomdp, problem, OPTIONS)
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    report = natgrad.verify_unbiased(lambda b: gpomdp(b, drop_ended=True), problem, OPTIONS)
    assert report.verdict == natgrad.Verdict.FAIL, str(report)


def test_a_simulator_whose_ended_episodes_stay_put_passes_the_sampler_check():
    mdp, gibbs, P = terminal_mdp()
    pi = np.array([gibbs.probabilities(s) for s in range(6)])

    def draw(M, seed):
        rng = np.random.default_rng(seed)
        states = np.zeros((M, HORIZON + 1), dtype=np.int64)
        costs = np.zeros((M, HORIZON + 1))
        for e in range(M):
            s = rng.choice(6, p=mdp.start)
            for t in range(HORIZON + 1):
                states[e, t] = s
                if s in (4, 5):
                    continue  # ended: it stays at s_T at no cost
                a = rng.choice(2, p=pi[s])
                costs[e, t] = mdp.costs[s, a]
                s = rng.choice(6, p=P[a, s])
        return states, costs

    report = natgrad.verify_mdp_sampler(draw, mdp, gibbs, HORIZON,
                                        natgrad.VerdictOptions(relative_tolerance=0.1, seed=2))
    assert report.verdict == natgrad.Verdict.PASS, str(report)
