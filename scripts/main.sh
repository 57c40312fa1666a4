#!/usr/bin/env bash
# The README's main job: set up, build only what it runs (the natgrad program and the test
# programs: target natgrad_verification; not the benchmarks, the Python module, the MPI suites),
# run the verification suite (label `fast` less the tests that need more than that: labels
# python, mpi; its statistical tests into a JUnit file of their own), then write the
# convergence report (natgrad report) with the suite's counts. Extra arguments go to natgrad
# report (e.g. --out DIR, --seed S, --quick). The whole `fast` suite is the test command's.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$repo/scripts/setup.sh" natgrad_verification
tests="$repo/build/verification-junit.xml" statistical="$repo/build/statistical-junit.xml"
run() { ctest --test-dir "$repo/build" --parallel "$(nproc)" "$@" >&2 ||
          echo "main.sh: some tests failed; the report's verification table counts them" >&2; }
run --label-regex fast --label-exclude "statistical|python|mpi" --output-junit "$tests"
run --label-regex statistical --output-junit "$statistical"
cd "$repo"  # the default --out is report/ in the repository
"$repo/build/natgrad" report --tests "$tests" --statistical-tests "$statistical" "$@"
