"""natgrad.strategies: cases valid by construction (the closed loop at the drawn discounted
radius, a truncating horizon within its epsilon, an MDP whose gradient does not vanish), printed
with the file the natgrad program takes back, and shrinking to the simplest valid case."""
import numpy as np
import pytest
from hypothesis import find, given, settings

import natgrad
from conftest import reference_json
from natgrad.strategies import VerdictTally, lq_cases, mdp_cases
from reinforce_numpy import reinforce


@settings(max_examples=40)
@given(case=lq_cases(discounted_radii=(0.5, 0.9)))
def test_lq_closed_loop_has_the_drawn_radius(case):
    s, p = case.system, case.policy
    radius = np.sqrt(s.gamma) * max(abs(np.linalg.eigvals(s.A + s.B @ p.K)))
    # A nilpotent shape (rho = 0) stays as it is; otherwise the radius is one of the list's.
    assert radius < 1e-6 or min(abs(radius - 0.5), abs(radius - 0.9)) < 1e-9
    assert np.all(np.linalg.eigvalsh(s.R) >= 0.1 - 1e-12)
    assert 1 <= case.horizon <= 10  # N = 0 only when asked for (min_horizon=0)


@settings(max_examples=20)
@given(case=lq_cases(kind=natgrad.HorizonKind.DISCOUNTED, truncation=1e-3))
def test_truncating_horizon_is_within_epsilon(case):
    targets = case.problem().targets
    assert np.linalg.norm(targets.truncation_bias) <= 1e-3 * np.linalg.norm(targets.gradient)


@settings(max_examples=30)
@given(case=mdp_cases(max_logit_spread=1.5))
def test_mdp_cases_are_valid(case):
    assert np.linalg.norm(case.problem().targets.gradient) > 1e-9
    for s in range(case.mdp.state_count):
        logits = np.log(case.policy.probabilities(s))
        assert logits.max() - logits.min() <= 1.5 + 1e-9


@settings(max_examples=30)
@given(case=mdp_cases(max_terminal=2))
def test_mdp_cases_with_terminal_states_end_their_episodes_there(case):
    S, terminal = case.mdp.state_count, case.mdp.terminal_states
    assert terminal == list(range(S - len(terminal), S)) and len(terminal) <= min(2, S - 1)
    batch = case.problem().sample(20, seed=case.seed)
    ended = batch.lengths < case.horizon + 1
    assert np.isin(batch.final_states[ended], terminal).all()


def test_lq_shrinks_to_the_simplest_case():
    case = find(lq_cases(), lambda c: True)
    s = case.system
    assert (s.state_dim, s.action_dim, case.horizon, s.gamma) == (1, 1, 1, 1.0)
    assert s.A.tolist() == [[0.0]] and s.B.tolist() == [[1.0]]
    assert s.Q.tolist() == [[1.0]] and s.R.tolist() == [[1.0]]
    assert case.policy.theta.tolist() == [0.0, 0.0] and case.seed == 0


def test_mdp_shrinks_to_the_simplest_case():
    case = find(mdp_cases(), lambda c: True)
    assert (case.mdp.state_count, case.mdp.action_count, case.policy.parameter_count) == (1, 2, 1)
    assert case.horizon == 1 and case.policy.theta.tolist() == [0.0]


def test_the_one_step_episode_is_drawn_only_when_asked_for():
    """N = 0 hides a dropped discount, a reward-to-go from t + 1 and a dropped last step."""
    assert find(lq_cases(min_horizon=0), lambda c: True).horizon == 0
    assert find(mdp_cases(min_horizon=0), lambda c: True).horizon == 0
    with pytest.raises(ValueError, match=r"max_horizon: must be >= min_horizon \(1\), got 0"):
        find(lq_cases(max_horizon=0), lambda c: True)
    with pytest.raises(ValueError, match="min_horizon: must be >= 0, got -1"):
        find(mdp_cases(min_horizon=-1), lambda c: True)


def test_a_planted_property_failure_shrinks_to_small_sizes():
    """A property that fails once the state has two dimensions ends on n = 2, m = 1."""
    case = find(lq_cases(), lambda c: c.system.state_dim >= 2)
    assert (case.system.state_dim, case.system.action_dim, case.horizon) == (2, 1, 1)


def test_a_printed_case_is_what_the_program_reads(tmp_path):
    case = find(lq_cases(), lambda c: c.horizon >= 3)
    printed = str(case)
    assert printed.startswith("LQ, N = 3 (finite horizon): n = 1, m = 1, seed 0\n")
    command, rest = printed.split("\n")[1], printed.split("case.json:\n", 1)[1]
    assert command == "references: " + case.reference_command("case.json")
    (tmp_path / "case.json").write_text(rest)
    cli = reference_json(case.reference_command("case.json"), tmp_path / "case.json")
    ref = natgrad.FiniteHorizonLqReference(case.system, case.policy, case.horizon)
    assert cli["J"] == ref.J and cli["grad"] == ref.gradient.tolist()


def test_a_tally_rejects_a_property_of_mostly_inconclusive_cases():
    """The example's REINFORCE decides most LQ cases at 4e4 episodes a case and few at 1 000; the
    plain recipe passes both properties, the tally rejects the second."""
    def run(max_episodes):
        tally = VerdictTally()

        @settings(max_examples=8)
        @given(case=lq_cases(max_state_dim=2, max_horizon=5))
        def prop(case):
            options = natgrad.VerdictOptions(relative_tolerance=0.25, max_episodes=max_episodes,
                                             seed=case.seed)
            tally.require_no_fail(natgrad.verify_unbiased(reinforce, case.problem(), options))
        prop()
        return tally

    decided = run(40_000)
    decided.require_decisive()
    assert decided.counts[natgrad.Verdict.FAIL] == 0
    starved = run(1_000)
    with pytest.raises(AssertionError, match="the property had no power at its tolerance"):
        starved.require_decisive()
