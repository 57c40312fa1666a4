"""Misuse of the Python API: every size and index that crosses into C++ is checked there, with
overflow-safe arithmetic, and refused with a ValueError naming the value and the rule, never read
out of bounds. The cases are the hostile ones: counts whose product wraps round 2^64 to a small
size that the arrays given would match, negative counts, indices past the end."""
import pathlib

import numpy as np
import pytest

import natgrad

MDP_FILE = str(pathlib.Path(__file__).parents[2] / "docs" / "examples" / "two_state_mdp.json")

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


def cart_pole_problem(horizon=50):
    return natgrad.Problem.finite_horizon_lq(
        natgrad.cart_pole(), natgrad.cart_pole_centre_policy(), horizon
    )


def test_a_batch_past_its_memory_bound_is_refused_before_it_is_drawn():
    with pytest.raises(ValueError, match=r"2147483647 episodes of .* GiB; a batch may take at most 8 GiB"):
        cart_pole_problem().sample(2**31 - 1)


def test_a_batch_drawn_in_chunks_is_the_batch_drawn_at_once():
    # 2 500 episodes are three chunks; each episode is that of its own stream.
    problem = cart_pole_problem(horizon=5)
    whole = problem.sample(2500, seed=3)
    for first in (0, 1023, 1024, 2048, 2499):
        alone = problem.sample(1, seed=3, stream=first)
        assert np.array_equal(whole.scores[first], alone.scores[0])
        assert np.array_equal(whole.states[first], alone.states[0])


def test_ctrl_c_ends_a_long_draw_within_a_chunk():
    import signal
    import threading
    import time

    problem = cart_pole_problem()
    timer = threading.Timer(0.3, lambda: signal.raise_signal(signal.SIGINT))
    started = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        problem.sample(400_000)  # 6.6 GB and 45 s if it ran: interrupted after 0.3 s
    timer.join()
    # A chunk of 1 024 cart-pole episodes of 51 steps takes about 0.1 s.
    assert time.monotonic() - started < 2.0


@pytest.mark.parametrize(
    "computation",
    [
        # about 12 s each to the end (10**7 cart-pole steps, 1.2 µs a step)
        lambda: natgrad.FiniteHorizonLqReference(
            natgrad.cart_pole(), natgrad.cart_pole_centre_policy(), 10**7
        ),
        lambda: natgrad.Problem.finite_horizon_lq(
            natgrad.cart_pole(), natgrad.cart_pole_centre_policy(), 10**7
        ),
        # about 10 s to the end: 10**7 steps of the two-state MDP's backward recursion
        lambda: natgrad.EpisodicMdpReference(*natgrad.read_mdp_file(MDP_FILE), 10**7),
    ],
    ids=["finite_horizon_reference", "finite_horizon_problem", "episodic_mdp_reference"],
)
def test_ctrl_c_ends_a_long_reference_within_milliseconds(computation):
    """SIGINT (by the kernel's timer, as a terminal's Ctrl-C comes from outside the interpreter)
    0.3 s into a reference's recursion: the C++ loop polls Python's signals every 10 ms, so the
    KeyboardInterrupt arrives in well under 4 s (0.3–0.5 s on an idle machine; freeing what was
    built and a loaded machine add the rest) instead of after the whole computation (7–15 s
    unsanitized, measured without the poll)."""
    import signal
    import time

    previous = signal.signal(signal.SIGALRM, signal.default_int_handler)
    try:
        started = time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        with pytest.raises(KeyboardInterrupt):
            computation()
        elapsed = time.monotonic() - started
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    assert elapsed < 4.0, f"KeyboardInterrupt after {elapsed:.2f} s"


def test_horizons_past_the_references_bounds_are_refused_at_once():
    system, policy = natgrad.cart_pole(), natgrad.cart_pole_centre_policy()
    rule = r"horizon N must lie in \[0, 10000000\], got 1000000000"
    with pytest.raises(ValueError, match=rule):
        natgrad.FiniteHorizonLqReference(system, policy, 10**9)
    with pytest.raises(ValueError, match=rule):
        natgrad.Problem.finite_horizon_lq(system, policy, 10**9)
    mdp, gibbs = natgrad.read_mdp_file(MDP_FILE)
    with pytest.raises(ValueError, match=r"\(N \+ 1\)·S·A = 1000000000·2·2 numbers"):
        natgrad.Problem.episodic_mdp(mdp, gibbs, 10**9 - 1)


COMPLEX_RULE = r"holds complex numbers: natgrad takes real ones"


@pytest.mark.parametrize(
    "make",
    [
        lambda z: natgrad.GaussianLinearPolicy(np.array([[1.0 + z, 0.0]]), np.zeros(1), 0.1),
        lambda z: natgrad.GaussianLinearPolicy(np.array([[1.0, 0.0]]), np.array([z]), 0.1),
        lambda z: natgrad.GibbsPolicy(2, 2, features(4) + z, np.zeros(2)),
    ],
    ids=["gain", "eta", "features"],
)
def test_complex_arrays_are_refused_not_cast_to_real(make):
    """NumPy's cast to float64 drops an imaginary part with only a ComplexWarning; natgrad refuses
    the array instead, even when the imaginary part is zero (the dtype is the rule). The control:
    the same real array is taken."""
    make(0.0)
    with pytest.raises(ValueError, match=COMPLEX_RULE):
        make(2j)
    with pytest.raises(ValueError, match=COMPLEX_RULE):
        make(0j)


def test_an_estimator_returning_complex_numbers_is_refused():
    problem = cart_pole_problem(horizon=5)

    def imaginary_estimate(batch):
        estimate = np.zeros(5, dtype=complex)
        estimate[0] = 1j
        return estimate

    with pytest.raises(ValueError, match="the estimator must return a 1-d array of real numbers"):
        natgrad.verify_unbiased(imaginary_estimate, problem)
    # The control: the same estimate as float64 is taken (and its bias judged: a fail).
    report = natgrad.verify_unbiased(lambda batch: imaginary_estimate(batch).real, problem)
    assert report.verdict == natgrad.Verdict.FAIL


@pytest.mark.parametrize("field, value, rule", [
    ("relative_tolerance", -1.0, "relative_tolerance: must be finite and > 0, got -1"),
    ("false_failure_rate", 0.0, r"false_failure_rate: must lie in \[1e-15, 1\), got 0"),
    ("pilot_batches", 1, "pilot_batches: must be >= 2, got 1"),
    ("max_episodes", 0, r"max_episodes: must lie in \[1, 1e12\], got 0"),
    ("batch_sizes", [2, 0], "batch_sizes: every size must be >= 1, got 0"),
])
def test_verdict_options_are_checked_when_made_and_when_set(field, value, rule):
    with pytest.raises(ValueError, match=rule):
        natgrad.VerdictOptions(**{field: value})
    options = natgrad.VerdictOptions()
    before = getattr(options, field)
    with pytest.raises(ValueError, match=rule):
        setattr(options, field, value)
    assert getattr(options, field) == before  # left as it was
