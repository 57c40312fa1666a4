"""Misuse of the Python API: every size and index that crosses into C++ is checked there, with
overflow-safe arithmetic, and refused with a ValueError naming the value and the rule, never read
out of bounds. The cases are the hostile ones: counts whose product wraps round 2^64 to a small
size that the arrays given would match, negative counts, indices past the end."""
import numpy as np
import pytest

import natgrad

# (2^62 + 1) * 4 = 4 modulo 2^64: unchecked, 4 feature rows pass for 2^62 + 1 states.
WRAPPING_STATES = 2**62 + 1


def features(rows, columns=2):
    return np.arange(float(rows * columns)).reshape(rows, columns)


@pytest.mark.parametrize(
    "states, actions, rule",
    [
        (WRAPPING_STATES, 4, "is not a size"),
        (-1, -4, "states S must be >= 1, got -1"),
        (0, 4, "states S must be >= 1, got 0"),
        (1, 0, "actions A must be >= 1, got 0"),
        (2, 3, "features must have S·A = 6 rows"),
    ],
)
def test_gibbs_policy_refuses_counts_that_do_not_fit_its_features(states, actions, rule):
    with pytest.raises(ValueError, match=rule):
        natgrad.GibbsPolicy(states, actions, features(4), np.zeros(2))


def test_gibbs_policy_refuses_states_and_actions_past_its_own():
    policy = natgrad.GibbsPolicy(2, 2, features(4), np.zeros(2))
    assert np.allclose(policy.probabilities(1), [0.5, 0.5])
    for call, rule in [
        (lambda: policy.probabilities(2), r"state: must lie in \[0, 1\], got 2"),
        (lambda: policy.probabilities(-1), r"state: must lie in \[0, 1\], got -1"),
        (lambda: policy.probabilities(10**6), "got 1000000"),
        (lambda: policy.score(2**61, 1), "got 2305843009213693952"),
        (lambda: policy.score(0, 2), r"action: must lie in \[0, 1\], got 2"),
    ]:
        with pytest.raises(ValueError, match=rule):
            call()


@pytest.mark.parametrize(
    "theta_size, state_dim, action_dim, rule",
    [
        # 4 * 2^62 + 4 = 4 modulo 2^64: four entries would pass for 2^62 gains a row.
        (4, 2**62, 4, "is not a size"),
        (0, -1, -1, "state_dim n must be >= 1, got -1"),
        (5, 4, 0, "action_dim m must be >= 1, got 0"),
        (3, 4, 1, "must have length 5, got 3"),
    ],
)
def test_gaussian_policy_from_theta_refuses_dimensions_that_are_not_sizes(
    theta_size, state_dim, action_dim, rule
):
    with pytest.raises(ValueError, match=rule):
        natgrad.GaussianLinearPolicy.from_theta(np.zeros(theta_size), state_dim, action_dim, 0.1)


def test_counts_past_the_index_type_are_refused_by_the_binding():
    # Past 2^63 - 1 no C++ count can hold the value: pybind11 refuses the conversion itself.
    with pytest.raises(TypeError):
        natgrad.GibbsPolicy(2**64 + 1, 4, features(4), np.zeros(2))
    with pytest.raises(TypeError):
        natgrad.GibbsPolicy(2, 2, features(4), np.zeros(2)).probabilities(2**64)
