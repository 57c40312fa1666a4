"""The harness on Python estimators: the worked examples' verdicts (a correct estimator passes,
its planted bug fails), eNAC in NumPy consistent with its exact limit and a planted bug
inconsistent, a Fisher estimate, replay from the seed, and how a wrong estimator is refused."""
import os
import subprocess
import sys
import time

import numpy as np
import pytest

import natgrad
from conftest import PYTHON_EXAMPLES
from reinforce_numpy import double_integrator, policy, reinforce


@pytest.fixture(scope="module")
def problem():
    return natgrad.Problem.finite_horizon_lq(double_integrator(), policy(), 5)


def run_example(program):
    """A worked example's exit code 0 says its estimator passed and its planted bug failed."""
    environment = {k: v for k, v in os.environ.items() if k != "NATGRAD_SEED"}
    run = subprocess.run(program, capture_output=True, text=True, env=environment)
    assert run.returncode == 0, run.stdout + run.stderr
    assert run.stdout.startswith("verdict: pass") and "\n\nverdict: fail" in run.stdout
    return run.stdout


def test_numpy_example_prints_the_reports_of_the_cpp_example():
    """The same estimator in NumPy and in C++ (docs/examples/custom_estimator), the same seed:
    the same episodes reach both, so the reports agree to the last printed digit and batch; each
    says how to replay it in its own language."""
    python = run_example([sys.executable, str(PYTHON_EXAMPLES / "reinforce_numpy.py")])
    cpp = run_example([os.environ["NATGRAD_CUSTOM_ESTIMATOR"]])

    def without_replay(report):
        return [line for line in report.splitlines() if not line.startswith("replay: ")]

    assert without_replay(python) == without_replay(cpp)
    assert "replay: natgrad.VerdictOptions(seed=" in python and "VerdictOptions::seed" not in python
    assert "replay: VerdictOptions::seed = " in cpp


def test_torch_example_passes_and_its_planted_bug_fails():
    run_example([sys.executable, str(PYTHON_EXAMPLES / "gpomdp_torch.py")])


def enac(batch, discounted_score=True):
    """Table 2's episodic NAC: regress the return on [psi, 1], psi = sum_t gamma^t grad log pi_t."""
    steps = batch.scores.shape[1]
    weights = batch.gamma ** np.arange(steps) if discounted_score else np.ones(steps)
    psi = np.einsum("t,etk->ek", weights, batch.scores)
    design = np.hstack([psi, np.ones((len(psi), 1))])
    w_and_J, *_ = np.linalg.lstsq(design, batch.discounted_costs.sum(axis=1), rcond=None)
    return w_and_J[:-1]


@pytest.mark.large_sample
def test_enac_is_consistent_and_an_undiscounted_score_is_not(problem):
    options = natgrad.VerdictOptions(relative_tolerance=0.1, batch_sizes=[20, 40], seed=3)
    limit = problem.targets.episodic_nac_limit
    good = natgrad.verify_consistent(enac, problem, limit, options)
    assert good.verdict == natgrad.Verdict.PASS, str(good)
    broken = natgrad.verify_consistent(lambda b: enac(b, discounted_score=False), problem, limit,
                                       options)
    assert broken.verdict == natgrad.Verdict.FAIL, str(broken)


def test_a_limit_is_tested_at_its_own_default_size(problem):
    """The mean's sizes (2, 20) would give eNAC's regression fewer episodes than unknowns and fail
    it; a limit's default n is 10(d + 1), and the report says each draw takes 3n episodes. (A
    loose δ, which leaves the sizes as they are: valgrind runs this test too.)"""
    report = natgrad.verify_consistent(enac, problem, problem.targets.episodic_nac_limit,
                                       natgrad.VerdictOptions(relative_tolerance=0.3, seed=3))
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    assert [s.episodes_per_batch for s in report.sizes] == [10 * (len(problem.labels) + 1)]
    assert "(3n a draw)" in report.statistic


def test_fisher_of_the_trajectory(problem):
    """E[(sum_t grad log pi_t)(sum_t grad log pi_t)'] = F_N (section 3.1: G = F); the same outer
    product of the discounted score sum estimates sum_t gamma^2t F_t instead, and fails."""
    def outer(batch, discount=1.0):
        psi = np.einsum("t,etk->ek", discount ** np.arange(batch.scores.shape[1]), batch.scores)
        return psi.T @ psi / len(psi)
    options = natgrad.VerdictOptions(relative_tolerance=0.1, seed=4)
    report = natgrad.verify_fisher(outer, problem, options)
    assert report.verdict == natgrad.Verdict.PASS, str(report)
    broken = natgrad.verify_fisher(lambda b: outer(b, discount=b.gamma), problem, options)
    assert broken.verdict == natgrad.Verdict.FAIL, str(broken)


@pytest.mark.large_sample
def test_report_fields_and_replay(problem):
    options = natgrad.VerdictOptions(relative_tolerance=0.2, max_episodes=200_000, seed=9)
    first = natgrad.verify_unbiased(reinforce, problem, options)
    again = natgrad.verify_unbiased(reinforce, problem, options)
    assert str(first) == str(again)  # one seed, the same run bit for bit
    assert str(first).startswith(f"verdict: {first.verdict}")
    assert first.labels == ["K[0][0]", "K[0][1]", "eta[0]"] == problem.labels
    assert np.array_equal(first.target, problem.targets.gradient)
    assert [s.episodes_per_batch for s in first.sizes] == [2, 20]
    assert first.seed == 9 and first.episodes <= 200_000
    for size in first.sizes:  # the bias over the tolerance, inside its 1 - beta interval
        assert 0 <= size.bias_least <= size.bias_estimate <= size.bias_bound
        assert f"bias {size.bias_estimate * 100:.4g} % of the tolerance" in str(first)
    assert first.passed == (first.verdict == natgrad.Verdict.PASS)


def test_progress_is_reported_and_a_wall_clock_budget_ends_the_verdict(problem):
    seen = []
    options = natgrad.VerdictOptions(relative_tolerance=0.5, seed=9, progress=seen.append)
    report = natgrad.verify_unbiased(reinforce, problem, options)
    assert seen and all(isinstance(p, natgrad.VerdictProgress) for p in seen)
    assert [p.episodes for p in seen] == sorted(p.episodes for p in seen)
    assert seen[-1].episodes == report.episodes and seen[-1].batches == report.sizes[-1].batches

    def slow(batch):  # a millisecond a batch: without a budget, tens of seconds here
        time.sleep(0.001)
        return reinforce(batch)
    timed = natgrad.VerdictOptions(relative_tolerance=0.05, seed=9, max_seconds=0.2)
    stopped = natgrad.verify_unbiased(slow, problem, timed)
    assert stopped.verdict == natgrad.Verdict.INCONCLUSIVE
    assert "the wall-clock budget of 0.2 s ran out" in stopped.reason
    assert all(size.out_of_time for size in stopped.sizes)
    with pytest.raises(ValueError, match="max_seconds: must be finite and >= 0"):
        natgrad.verify_unbiased(reinforce, problem, natgrad.VerdictOptions(max_seconds=-1.0))


def test_a_wrong_estimator_is_refused_by_name(problem):
    options = natgrad.VerdictOptions(max_episodes=10_000)
    with pytest.raises(ValueError, match=r"must return a 1-d array, got an array of shape \(3, 1\)"):
        natgrad.verify_unbiased(lambda b: np.zeros((3, 1)), problem, options)
    with pytest.raises(ValueError, match="must have 3 entries|size|entries"):
        natgrad.verify_unbiased(lambda b: np.zeros(4), problem, options)
    with pytest.raises(ValueError, match="relative_tolerance"):
        natgrad.verify_unbiased(reinforce, problem, natgrad.VerdictOptions(relative_tolerance=-1))


def test_a_torch_tensor_with_grad_is_refused_by_name(problem):
    import torch  # here alone: the other tests run where torch cannot (under valgrind)
    with pytest.raises(ValueError, match="NumPy cannot convert.*detach"):
        natgrad.verify_unbiased(lambda b: torch.zeros(3, requires_grad=True), problem,
                                natgrad.VerdictOptions(max_episodes=10_000))


def test_the_estimators_own_exception_comes_through(problem):
    class Planted(Exception):
        pass

    def raises(batch):
        raise Planted("from the estimator")
    with pytest.raises(Planted, match="from the estimator"):
        natgrad.verify_unbiased(raises, problem)


def test_a_calibration_run_counts_the_verdicts_at_consecutive_seeds(problem):
    """repeat_verdict as RepeatVerdict: verdict(seed) at first_seed ... in order, counted, with
    the seeds of each outcome and the binomial tail. A correct REINFORCE at a loose δ passes at
    every seed; the same estimator scaled by 2.25 (a bias of 2.5 δ) fails at every seed. (A loose δ:
    valgrind runs this test too, at about fifty times the cost.)"""

    def verdict(scale):
        def at(seed):
            options = natgrad.VerdictOptions(relative_tolerance=0.5, max_episodes=200_000, seed=seed)
            return natgrad.verify_unbiased(lambda b: scale * reinforce(b), problem, options)

        return at

    correct = natgrad.repeat_verdict(verdict(1.0), 40, 3)
    assert correct.first_seed == 40 and len(correct.verdicts) == 3
    assert correct.count(natgrad.Verdict.PASS) == 3 and correct.count(natgrad.Verdict.FAIL) == 0
    assert correct.upper_tail(natgrad.Verdict.FAIL, 1e-4) == 1.0  # P(Bin ≥ 0)
    biased = natgrad.repeat_verdict(verdict(2.25), 40, 3)
    assert biased.seeds(natgrad.Verdict.FAIL) == [40, 41, 42]
    assert biased.upper_tail(natgrad.Verdict.FAIL, 0.5) == pytest.approx(0.125)
    # The replay: the verdict at a listed seed is that repetition's.
    assert verdict(2.25)(41).verdict == natgrad.Verdict.FAIL
    with pytest.raises(ValueError, match="must return a VerdictReport or a Verdict, got a int"):
        natgrad.repeat_verdict(lambda seed: 3, 0, 2)
    with pytest.raises(ValueError, match="repetitions: must be >= 1, got 0"):
        natgrad.repeat_verdict(verdict(1.0), 0, 0)
