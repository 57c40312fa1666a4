"""Hypothesis strategies of the harness's problems, valid by construction, shrinking towards the
simplest valid problem: the Python twins of natgrad's RapidCheck generators (GenLqCase,
GenMdpCase; docs/verification.md, "Property-test your own estimator"). A failing property
prints the case it shrank to (``print(case)`` or Hypothesis' falsifying example) with the
documented file and the natgrad call that computes its references.

LQ: the closed loop A_K = A + BK is a shape matrix scaled to a chosen discounted spectral radius
sqrt(gamma) rho(A_K) (no rejection), A = A_K - BK; Q, R = 0.1I + 0.9(I + G)(I + G)' and Sigma0,
SigmaT = 0.1 (the same form); B = [I 0]' + G; every G, the shape, K, eta and mu0 are entries on a
grid of quarters in [-2, 2]. Shrinking: n, m -> 1, N -> min_horizon (1), gamma and the radius
-> the first of their lists, every grid entry -> 0: x' = u + w, Q = R = I, K = 0.

Finite MDPs: each (s, a) moves to `branching` drawn successors with weights 1 + k/4, costs
c(s, a) = a + grid, start weights 1 + k/4, phi(s, a) = [a; 0 ...] + grid, theta on the grid scaled
so that no state's logits spread by more than `max_logit_spread`. Shrinking: S -> 1, A -> 2,
k, branching -> 1, successors -> state 0, the grid -> 0. Cases whose grad J vanishes are not
drawn.

For the DISCOUNTED kind N is the first of ceil(ln eps / ln gamma), doubled, whose exact truncation
shift |grad J_N - grad J| is at most eps |grad J|.

VerdictTally counts a property's verdicts and rejects one whose cases were mostly inconclusive.
"""
import math

import numpy as np
from hypothesis import assume, strategies as st

from ._natgrad import (FiniteMdp, GaussianLinearPolicy, GibbsPolicy, HorizonKind, LqCase,
                       LqSystem, MdpCase, Verdict)

GRID_STEPS = 8
VANISHING_GRADIENT = 1e-9
MAX_TRUNCATED_HORIZON = 1 << 14


def grid_entries(step=0.25):
    """k*step, k in [-8, 8], drawn as z in [0, 16] decoded 0, step, -step, 2 step, ...: shrinks
    to 0 through smaller magnitudes."""
    return st.integers(0, 2 * GRID_STEPS).map(
        lambda z: ((z + 1) // 2) * (1 if z % 2 else -1) * step)


def _grid(draw, rows, cols):
    return np.array([[draw(grid_entries()) for _ in range(cols)] for _ in range(rows)])


def _weight(draw):
    return 1.0 + draw(st.integers(0, GRID_STEPS)) / 4.0


def _spd(draw, n):
    L = np.eye(n) + _grid(draw, n, n) / 2.0
    return 0.1 * np.eye(n) + 0.9 * L @ L.T


def _seed(draw):
    return draw(st.integers(0, 2**64 - 1))


def _with_truncated_horizon(make, truncation, gamma):
    horizon = math.ceil(math.log(truncation) / math.log(gamma))
    while horizon <= MAX_TRUNCATED_HORIZON:
        case = make(horizon)
        targets = case.problem().targets
        gradient = np.linalg.norm(targets.gradient)
        if gradient <= VANISHING_GRADIENT or \
                np.linalg.norm(targets.truncation_bias) <= truncation * gradient:
            return case
        horizon *= 2
    raise ValueError(f"truncation: no horizon up to {MAX_TRUNCATED_HORIZON} truncates the "
                     "infinite horizon this closely")


def _require(condition, rule):
    if not condition:
        raise ValueError(rule)


def _require_horizons(min_horizon, max_horizon):
    _require(min_horizon >= 0, f"min_horizon: must be >= 0, got {min_horizon}")
    _require(max_horizon >= min_horizon,
             f"max_horizon: must be >= min_horizon ({min_horizon}), got {max_horizon} "
             "(min_horizon=0 allows the one-step episode, N = 0)")


@st.composite
def lq_cases(draw, kind=HorizonKind.FINITE, max_state_dim=4, max_action_dim=2, min_horizon=1,
             max_horizon=10, gammas=None, discounted_radii=(0.5, 0.2, 0.8, 0.9),
             nonzero_start_mean=True, sigma_min=0.1, truncation=1e-4):
    """LqCase of n <= max_state_dim states, m <= max_action_dim actions, min_horizon <= N <=
    max_horizon (FINITE; N = 0, the one-step episode where many bugs vanish, only when asked
    for by min_horizon=0); gammas default to (1, 0.9, 0.5) for FINITE, (0.5, 0.8, 0.9) for
    DISCOUNTED."""
    finite = kind == HorizonKind.FINITE
    gammas = gammas or ((1.0, 0.9, 0.5) if finite else (0.5, 0.8, 0.9))
    _require(max_state_dim >= 1 and max_action_dim >= 1,
             "max_state_dim, max_action_dim: must be >= 1")
    _require_horizons(min_horizon, max_horizon)
    _require(all(0 < g <= 1 and (finite or g < 1) for g in gammas),
             f"gammas: must lie in (0, 1{']' if finite else ')'}, got {list(gammas)}")
    _require(all(0 < r < 1 for r in discounted_radii),
             f"discounted_radii: must lie in (0, 1), got {list(discounted_radii)}")
    n = draw(st.integers(1, max_state_dim))
    m = draw(st.integers(1, max_action_dim))
    horizon = draw(st.integers(min_horizon, max_horizon)) if finite else 0
    gamma = draw(st.sampled_from(gammas))
    radius = draw(st.sampled_from(discounted_radii))

    closed_loop = _grid(draw, n, n)
    rho = max(abs(np.linalg.eigvals(closed_loop)))
    if rho > 0:
        closed_loop *= radius / (math.sqrt(gamma) * rho)
    B = np.eye(n, m) + _grid(draw, n, m)
    K = _grid(draw, m, n)
    eta = _grid(draw, m, 1)[:, 0]
    mu0 = _grid(draw, n, 1)[:, 0]
    if nonzero_start_mean:
        mu0[0] = 0.5 + draw(st.integers(0, 6)) / 4.0
    Q, R, Sigma0, SigmaT = _spd(draw, n), _spd(draw, m), 0.1 * _spd(draw, n), 0.1 * _spd(draw, n)
    system = LqSystem(A=closed_loop - B @ K, B=B, Q=Q, R=R, Sigma0=Sigma0, SigmaT=SigmaT,
                      mu0=mu0, gamma=gamma)
    policy = GaussianLinearPolicy(K, eta, sigma_min)
    seed = _seed(draw)
    make = lambda N: LqCase(system, policy, N, kind, seed)  # noqa: E731
    return make(horizon) if finite else _with_truncated_horizon(make, truncation, gamma)


@st.composite
def mdp_cases(draw, kind=HorizonKind.FINITE, max_states=6, max_actions=3, max_features=3,
              max_branching=3, min_horizon=1, max_horizon=10, gammas=(0.9, 0.5, 0.95),
              max_logit_spread=2.0, truncation=1e-4, max_terminal=0):
    """MdpCase of S <= max_states states, 2 <= A <= max_actions actions, k <= max_features
    features, each (s, a) with <= max_branching successors, min_horizon <= N <= max_horizon
    (FINITE; N = 0 only when asked for, as in lq_cases); the last T <= min(max_terminal, S - 1)
    states terminal (absorbing at zero cost: episodes end there)."""
    finite = kind == HorizonKind.FINITE
    _require(max_states >= 1 and max_actions >= 2 and max_features >= 1 and max_branching >= 1,
             "max_states, max_features, max_branching: must be >= 1; max_actions >= 2")
    _require_horizons(min_horizon, max_horizon)
    _require(all(0 < g < 1 for g in gammas), f"gammas: must lie in (0, 1), got {list(gammas)}")
    _require(max_terminal >= 0, f"max_terminal: must be >= 0, got {max_terminal}")
    S = draw(st.integers(1, max_states))
    A = draw(st.integers(2, max_actions))
    k = draw(st.integers(1, max_features))
    branching = draw(st.integers(1, max_branching))
    horizon = draw(st.integers(min_horizon, max_horizon)) if finite else 0
    gamma = draw(st.sampled_from(gammas))
    terminal = draw(st.integers(0, min(max_terminal, S - 1))) if max_terminal > 0 else 0

    P = np.zeros((A, S, S))
    for a in range(A):
        for s in range(S):
            if s >= S - terminal:
                P[a, s, s] = 1.0  # absorbing
                continue
            successors = [(draw(st.integers(0, S - 1)), _weight(draw)) for _ in range(branching)]
            total = sum(w for _, w in successors)
            for next_state, w in successors:
                P[a, s, next_state] += w / total  # repeated successors add up
    costs = _grid(draw, S, A) + np.arange(A)
    costs[S - terminal:] = 0.0
    start = np.array([_weight(draw) for _ in range(S)])
    start /= start.sum()
    features = _grid(draw, S * A, k)
    features[:, 0] += np.arange(S * A) % A
    theta = _grid(draw, k, 1)[:, 0]
    logits = (features @ theta).reshape(S, A)
    spread = (logits.max(axis=1) - logits.min(axis=1)).max()
    if spread > max_logit_spread:
        theta *= max_logit_spread / spread
    mdp = FiniteMdp(P, costs, start, gamma, terminal=list(range(S - terminal, S)))
    policy = GibbsPolicy(S, A, features, theta)
    seed = _seed(draw)
    make = lambda N: MdpCase(mdp, policy, N, kind, seed)  # noqa: E731
    case = make(horizon) if finite else _with_truncated_horizon(make, truncation, gamma)
    assume(np.linalg.norm(case.problem().targets.gradient) > VANISHING_GRADIENT)
    return case


class VerdictTally:
    """A property's verdicts, counted. In the property call ``require_no_fail(report)``: it fails
    the case on "fail", as ``assert report.verdict != Verdict.FAIL`` does; after the run call
    ``require_decisive()``, which fails unless at least ``min_decisive`` of the cases decided
    (pass or fail). A property whose cases are mostly inconclusive passes whatever the estimator
    does at its tolerance; the plain recipe cannot tell."""

    def __init__(self):
        self.counts = {Verdict.PASS: 0, Verdict.FAIL: 0, Verdict.INCONCLUSIVE: 0}

    def require_no_fail(self, report):
        self.counts[report.verdict] += 1
        assert report.verdict != Verdict.FAIL, str(report)

    @property
    def decisive_share(self):
        total = sum(self.counts.values())
        return (self.counts[Verdict.PASS] + self.counts[Verdict.FAIL]) / total if total else 0.0

    def require_decisive(self, min_decisive=0.8):
        if self.decisive_share < min_decisive:
            pass_, fail, open_ = (self.counts[v] for v in
                                  (Verdict.PASS, Verdict.FAIL, Verdict.INCONCLUSIVE))
            raise AssertionError(
                f"the property had no power at its tolerance: {100 * self.decisive_share:.3g} % "
                f"of its cases decided, {100 * min_decisive:.3g} % needed ({pass_} pass, {fail} "
                f"fail, {open_} inconclusive); raise the per-case budget or the tolerance")
