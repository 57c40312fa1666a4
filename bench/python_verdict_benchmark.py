"""Time to a verdict from Python against the same check in C++: the checks of
bench/verdict_benchmark.cc (problem, options, seed; estimators that compute what its C++ ones
do) run from Python, interleaved with runs of that benchmark (one iteration each, so that both
sides see the same machine), medians over the repetitions. Prints per check the two medians,
their ratio, the estimator's calls per run and the Python path's time per call beyond C++'s.

    PYTHONPATH=build/python python3 bench/python_verdict_benchmark.py build/bench/verdict_benchmark
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

import natgrad

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "docs/examples/python"))
from reinforce_numpy import reinforce  # noqa: E402  (the worked example: scores from raw arrays)


def reinforce_scores(batch):
    """REINFORCE without a baseline on the batch's scores: natgrad's EstimateReinforce(kNone)."""
    return (batch.scores.sum(axis=1) * batch.discounted_costs.sum(axis=1)[:, None]).mean(axis=0)


def first_score(batch):
    return batch.scores[0, 0]


def cart_pole():
    return natgrad.Problem.finite_horizon_lq(natgrad.cart_pole(),
                                             natgrad.cart_pole_centre_policy(), 300), 20_000


def scalar():
    one = np.ones((1, 1))
    system = natgrad.LqSystem(A=0.5 * one, B=one, Q=one, R=one, Sigma0=0.1 * one,
                              SigmaT=0.1 * one, mu0=[0.5], gamma=1.0)
    policy = natgrad.GaussianLinearPolicy(np.zeros((1, 1)), [0.0], 0.1)
    return natgrad.Problem.finite_horizon_lq(system, policy, 0), 200_000


CHECKS = [  # C++ benchmark, problem, Python estimator
    ("BM_VerdictCartPoleReinforce", cart_pole, reinforce_scores),
    ("BM_VerdictCartPoleFirstScore", cart_pole, first_score),
    ("BM_VerdictScalarFirstScore", scalar, first_score),
    (None, cart_pole, reinforce),
]


def python_run(make_problem, estimator):
    problem, episodes = make_problem()
    options = natgrad.VerdictOptions(relative_tolerance=0.1, max_episodes=episodes, seed=1)
    calls = 0

    def counted(batch):
        nonlocal calls
        calls += 1
        return estimator(batch)
    start = time.perf_counter()
    report = natgrad.verify_unbiased(counted, problem, options)
    return time.perf_counter() - start, calls, report.verdict


def cpp_run(program, name):
    out = subprocess.run([program, f"--benchmark_filter=^{name}$", "--benchmark_min_time=0",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True)
    (run,) = json.loads(out.stdout)["benchmarks"]
    return run["real_time"] / 1e3  # ms -> s


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cpp_benchmark", help="the verdict_benchmark program")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    for name, make_problem, estimator in CHECKS:
        py, cpp = [], []
        for _ in range(args.repetitions):
            seconds, calls, verdict = python_run(make_problem, estimator)
            py.append(seconds)
            if name:
                cpp.append(cpp_run(args.cpp_benchmark, name))
        line = (f"{name or 'the worked example'} ({estimator.__name__}): Python "
                f"{statistics.median(py) * 1e3:.0f} ms, {calls} calls, {verdict}")
        if name:
            p, c = statistics.median(py), statistics.median(cpp)
            line += (f"; C++ {c * 1e3:.0f} ms; ratio {p / c:.2f}; "
                     f"{(p - c) / calls * 1e6:.1f} us a call beyond C++")
        print(line, flush=True)


if __name__ == "__main__":
    main()
