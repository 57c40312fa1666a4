#!/usr/bin/env bash
# natgrad-selftest as a user meets it: the installed program passes on this machine; the same
# program linked with a planted defect, a ScoreEpisode that drops its discount (the episodes
# every LQ estimator reads), fails, naming the LQ families and leaving the MDP families (which
# score their episodes elsewhere) passing.
#   selftest_test.sh BUILD_DIR PLANTED_PROGRAM ORIGINAL_SOURCE PLANTED_SOURCE
set -euo pipefail
build_dir=$1 planted_program=$2 original=$3 planted=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
"$work/prefix/bin/natgrad-selftest" --cases 100 | tee "$work/installed.txt"
grep -q "natgrad-selftest: passed" "$work/installed.txt"

if cmp -s "$original" "$planted"; then
  echo "selftest_test: the planted defect changed nothing" >&2
  exit 1
fi
status=0
"$planted_program" --cases 100 >"$work/planted.txt" || status=$?
grep -E "^(ok|FAIL)|^natgrad-selftest" "$work/planted.txt"
[[ $status -eq 1 ]]
grep -q "^FAIL  lq-finite" "$work/planted.txt"
grep -q "^FAIL  lq-discounted" "$work/planted.txt"
grep -q "^ok    mdp-finite" "$work/planted.txt"
echo "selftest_test: the installed natgrad passes, the one without its discount fails"
