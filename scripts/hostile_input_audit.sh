#!/usr/bin/env bash
# The hostile-input audit, rerun from a build tree: every surface's cases with their outcomes
# counted as docs/verification.md's table does ("Hostile input: the audit").
#   ./scripts/hostile_input_audit.sh [BUILD_DIR]      (default build/)
# The surfaces:
#   * the command line: the cases of verify/tests/cli/cli_test.sh and the write errors of
#     output_paths_test.sh, each classified by verify/tests/cli/outcome.sh (hang, crash,
#     wrong exit, garbage, misleading, clean);
#   * the readers: reader_fuzz_property's RapidCheck mutants of the system file, the MDP file
#     and a CTest JUnit file (its seed documents are in the property), at 5 seeds × 3 000 —
#     each must read (and its references compute) or be refused, never another outcome;
#   * the output paths and signals: output_paths_test.sh's and interrupt_test.sh's scenarios
#     (a failed check there is counted as data loss: an output lost, left or misdirected);
#   * the Python API: verify/python/test_misuse.py (in Debian's interpreter, or NATGRAD_PYTHON),
#     one case a test (a failure counted as a wrong exit: no ValueError where one was due).
# Prints a Markdown table; exits 1 if any case is not clean.
set -uo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export NATGRAD_AUDIT_LOG="$work/cases.tsv"
: >"$NATGRAD_AUDIT_LOG"
kinds=(clean misleading wrong-exit crash hang garbage data-loss)

# row SURFACE COUNT KIND [COUNT KIND …]: adds counted outcomes of a surface.
row() {
  local surface=$1
  shift
  while (($# >= 2)); do
    for ((k = 0; k < $1; ++k)); do printf '%s\t%s\n' "$surface" "$2" >>"$NATGRAD_AUDIT_LOG"; done
    shift 2
  done
}

echo "audit: the command line" >&2
bash "$repo/verify/tests/cli/cli_test.sh" "$build/natgrad" "$repo" >"$work/cli.log" 2>&1
bash "$repo/verify/tests/cli/output_paths_test.sh" "$build/natgrad" "$build/verify/natgrad-selftest" \
  "$repo" >"$work/paths.log" 2>&1

echo "audit: the readers (3 × 15 000 mutants)" >&2
for seed in 1 2 3 4 5; do
  RC_PARAMS="seed=$seed max_success=3000" "$build/properties/reader_fuzz_property" >"$work/fuzz.log" 2>&1
  rc=$?
  passed=$(grep -c '^OK, passed 3000 tests' "$work/fuzz.log")
  failed=$((3 - passed))
  if ((rc > 128)); then
    row "readers (mutated JSON and JUnit)" $((3000 * passed)) clean 1 crash
  else
    row "readers (mutated JSON and JUnit)" $((3000 * passed)) clean "$failed" wrong-exit
  fi
done

echo "audit: output paths and signals" >&2
for scenario in output_paths interrupt; do
  script="$repo/verify/tests/cli/${scenario}_test.sh"
  # One check a `fail` call in the script (less expect_refusal's own, counted with the cases).
  checks=$(grep -cE '\bfail "' "$script")
  [[ $scenario == output_paths ]] && checks=$((checks - 1))
  if [[ $scenario == interrupt ]]; then
    bash "$script" "$build/natgrad" >"$work/$scenario.log" 2>&1
  else
    cp "$work/paths.log" "$work/$scenario.log"
  fi
  failed=$(grep '^FAIL: ' "$work/$scenario.log" | grep -vc '): exited')
  row "$scenario scenarios" $((checks - failed)) clean "$failed" data-loss
done

echo "audit: the Python API" >&2
(cd "$build" && PYTHONPATH=python "${NATGRAD_PYTHON:-/usr/bin/python3}" -m pytest -q -p no:cacheprovider \
  --junitxml="$work/python.xml" "$repo/verify/python/test_misuse.py" >"$work/python.log" 2>&1)
rc=$?
tests=$(grep -o 'tests="[0-9]*"' "$work/python.xml" | head -1 | tr -dc 0-9)
failures=$(grep -o 'failures="[0-9]*"' "$work/python.xml" | head -1 | tr -dc 0-9)
errors=$(grep -o 'errors="[0-9]*"' "$work/python.xml" | head -1 | tr -dc 0-9)
if ((rc > 128)) || [[ -z $tests ]]; then
  row "Python API" 1 crash
else
  row "Python API" $((tests - failures - errors)) clean $((failures + errors)) wrong-exit
fi

# The table: one row a surface, then the whole.
printf '| surface | tried |'
for kind in "${kinds[@]}"; do printf ' %s |' "$kind"; done
printf '\n|---|---|'
for _ in "${kinds[@]}"; do printf -- '---|'; done
printf '\n'
awk -F '\t' -v kinds="${kinds[*]}" '
  { count[$1, $2]++; tried[$1]++; total[$2]++; all++; if (!($1 in seen)) { seen[$1]; order[++n] = $1 } }
  END {
    split(kinds, k, " ")
    for (i = 1; i <= n; ++i) {
      printf "| %s | %d |", order[i], tried[order[i]]
      for (j = 1; j <= length(k); ++j) printf " %d |", count[order[i], k[j]]
      printf "\n"
    }
    printf "| **all** | **%d** |", all
    for (j = 1; j <= length(k); ++j) printf " **%d** |", total[k[j]]
    printf "\n"
  }' "$NATGRAD_AUDIT_LOG"
bad=$(cut -f2 "$NATGRAD_AUDIT_LOG" | grep -vc '^clean$')
((bad == 0)) || { echo "audit: $bad case(s) not clean; logs:" >&2; grep -h '^FAIL' "$work"/*.log >&2; exit 1; }
