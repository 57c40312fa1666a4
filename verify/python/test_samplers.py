"""Batches as arrays: their shapes and types, bit-for-bit replay from (seed, stream), episode e
of a batch being stream + e, and the arrays' content against NumPy routes of their own (the
Gaussian policy's score from the raw states and actions, the costs x'Qx + u'Ru, the transition
noise's covariance, the MDP's transitions)."""
import numpy as np
import pytest

import natgrad
from conftest import DOCS_EXAMPLES
from reinforce_numpy import double_integrator, episode_scores, policy


@pytest.fixture(scope="module")
def lq_problem():
    return natgrad.Problem.finite_horizon_lq(double_integrator(), policy(), 5)


@pytest.fixture(scope="module")
def mdp_problem():
    mdp, gibbs = natgrad.read_mdp_file(DOCS_EXAMPLES / "two_state_mdp.json")
    return natgrad.Problem.episodic_mdp(mdp, gibbs, 4), mdp


def test_lq_batch_shapes(lq_problem):
    b = lq_problem.sample(3, seed=5)
    assert b.episodes == 3
    assert b.states.shape == (3, 6, 2) and b.final_states.shape == (3, 2)
    assert b.actions.shape == (3, 6, 1) and b.costs.shape == (3, 6)
    assert b.scores.shape == (3, 6, 3) and b.discounted_costs.shape == (3, 6)
    assert b.start_features.shape == (3, 4)  # x_0's 3 quadratic monomials and 1 (n = 2)
    assert b.gamma == 0.9 and b.policy.parameter_count == 3
    assert all(a.dtype == np.float64 for a in (b.states, b.actions, b.costs, b.scores))


def test_a_batch_is_a_pure_function_of_its_seed(lq_problem):
    a, b = lq_problem.sample(4, seed=11, stream=3), lq_problem.sample(4, seed=11, stream=3)
    for name in ("states", "final_states", "actions", "costs", "scores", "discounted_costs"):
        assert np.array_equal(getattr(a, name), getattr(b, name))
    # Episode e is stream + e: the last three episodes are the batch drawn one stream later.
    later = lq_problem.sample(3, seed=11, stream=4)
    assert np.array_equal(a.states[1:], later.states) and np.array_equal(a.scores[1:], later.scores)
    assert not np.array_equal(a.states, lq_problem.sample(4, seed=12, stream=3).states)


def test_lq_arrays_agree_with_numpy(lq_problem):
    b = lq_problem.sample(2000, seed=3)
    system = double_integrator()
    # The score summed over steps, from the raw states and actions (the worked example's NumPy).
    assert np.allclose(episode_scores(b), b.scores.sum(axis=1), rtol=1e-12, atol=1e-12)
    x, u = b.states, b.actions
    costs = np.einsum("eti,ij,etj->et", x, system.Q, x) + np.einsum("eti,ij,etj->et", u, system.R, u)
    assert np.allclose(b.costs, costs, rtol=1e-12, atol=0)
    assert np.allclose(b.discounted_costs, b.costs * 0.9 ** np.arange(6), rtol=1e-15, atol=0)
    # w_t = x_{t+1} - Ax_t - Bu_t ~ N(0, SigmaT): 12 000 draws estimate each entry of SigmaT to a
    # standard error of sqrt(2/12000) of its scale (1.3 %); 10 % is 7.7 standard errors: a
    # correct sampler fails with probability below 1e-13.
    nxt = np.concatenate([x[:, 1:], b.final_states[:, None]], axis=1)
    w = (nxt - x @ system.A.T - u @ system.B.T).reshape(-1, 2)
    assert np.abs(np.cov(w.T) - system.SigmaT).max() <= 0.1 * np.abs(system.SigmaT).max()


def test_mdp_batch_holds_indices_of_possible_paths(mdp_problem):
    problem, mdp = mdp_problem
    b = problem.sample(50, seed=2)
    assert b.states.dtype == np.int64 and b.states.shape == (50, 5) and b.final_states.shape == (50,)
    assert b.policy is None and b.start_features is None
    P = np.array([mdp.transition(a) for a in range(mdp.action_count)])
    nxt = np.concatenate([b.states[:, 1:], b.final_states[:, None]], axis=1)
    assert (P[b.actions, b.states, nxt] > 0).all()
    assert np.array_equal(b.costs, mdp.costs[b.states, b.actions])


def test_reaching_batch_has_scores_and_no_paths():
    task = natgrad.ReachingTask.unit_reach()
    b = natgrad.reaching_problem(task, np.zeros(task.weight_count)).sample(2)
    assert b.states is None and b.actions is None and b.costs is None
    assert b.scores.shape == (2, 100, 10)


def test_bad_sample_arguments_are_refused(lq_problem):
    with pytest.raises(ValueError, match="a batch needs >= 1 episode, got 0"):
        lq_problem.sample(0)
