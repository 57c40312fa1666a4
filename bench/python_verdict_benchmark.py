"""Time to a verdict from Python at a fixed budget on the cart-pole (N = 300): the same checks as
bench/verdict_benchmark.cc (problem, options, seed; the first two estimators compute what its
C++ ones do), timed over repetitions; prints the medians, the estimator's calls per run and,
with the C++ medians given (--cpp-reinforce-ms, --cpp-first-score-ms), the ratios and the
per-call overhead of the Python path. Run with the build's package on PYTHONPATH:

    PYTHONPATH=build/python python3 bench/python_verdict_benchmark.py --cpp-first-score-ms T
"""
import argparse
import pathlib
import statistics
import sys
import time

import natgrad

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "docs/examples/python"))
from reinforce_numpy import reinforce  # noqa: E402  (the worked example: scores from raw arrays)


def reinforce_scores(batch):
    """REINFORCE without a baseline on the batch's scores: natgrad's EstimateReinforce(kNone)."""
    return (batch.scores.sum(axis=1) * batch.discounted_costs.sum(axis=1)[:, None]).mean(axis=0)


def first_score(batch):
    return batch.scores[0, 0]


def time_check(estimator, repetitions):
    problem = natgrad.Problem.finite_horizon_lq(natgrad.cart_pole(),
                                                natgrad.cart_pole_centre_policy(), 300)
    options = natgrad.VerdictOptions(relative_tolerance=0.1, max_episodes=20_000, seed=1)
    calls = 0

    def counted(batch):
        nonlocal calls
        calls += 1
        return estimator(batch)
    times = []
    for _ in range(repetitions):
        calls = 0
        start = time.perf_counter()
        report = natgrad.verify_unbiased(counted, problem, options)
        times.append(time.perf_counter() - start)
    return statistics.median(times), calls, report


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--cpp-reinforce-ms", type=float)
    parser.add_argument("--cpp-first-score-ms", type=float)
    args = parser.parse_args()
    rows = [("REINFORCE on batch.scores", reinforce_scores, args.cpp_reinforce_ms),
            ("first score (no work)", first_score, args.cpp_first_score_ms),
            ("REINFORCE from raw states (the worked example)", reinforce, None)]
    for name, estimator, cpp_ms in rows:
        seconds, calls, report = time_check(estimator, args.repetitions)
        line = f"{name}: median {seconds * 1e3:.1f} ms, {calls} calls, {report.verdict}"
        if cpp_ms:
            line += (f"; C++ {cpp_ms:.1f} ms, ratio {seconds * 1e3 / cpp_ms:.2f}, "
                     f"{(seconds * 1e3 - cpp_ms) / calls * 1e3:.1f} us a call more")
        print(line)


if __name__ == "__main__":
    main()
