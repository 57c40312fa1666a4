#!/usr/bin/env bash
# The property-test example (docs/examples/property_test) against an installed natgrad, as an
# outside project would use it: the correct estimator passes 200 cases of each property; two
# bugs planted in copies of it (the discount dropped; every step scored with the first step's
# score) fail, and each failure names a problem shrunk to one action and at most two states (LQ)
# or one state and two actions (MDP), whose printed file the installed natgrad program accepts
# with the printed reference command.
set -euo pipefail
build_dir=$1
example=$2
source "$(dirname "${BASH_SOURCE[0]}")/build_directory.sh" "$build_dir" property_example
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
export RC_PARAMS="seed=20261214 max_success=200"
natgrad="$work/prefix/bin/natgrad"

# build NAME SED-SCRIPT: a copy of the example with the edit applied, configured and built.
build() {
  mkdir -p "$work/$1"
  cp "$example/CMakeLists.txt" "$work/$1/"
  sed "$2" "$example/main.cc" >"$work/$1/main.cc"
  if [[ -n "$2" ]] && cmp -s "$example/main.cc" "$work/$1/main.cc"; then
    echo "property_example_test: the edit '$2' changed nothing" >&2
    exit 1
  fi
  cmake -S "$work/$1" -B "$work/$1/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
  cmake --build "$work/$1/build" >/dev/null
}

# expect_shrunk NAME PROPERTY SIZES: the property fails, and its counterexample has SIZES; the
# case's file, saved as case.json, is accepted by the printed reference command.
expect_shrunk() {
  local out="$work/$1/out.txt"
  if "$work/$1/build/property_test" --gtest_filter="$2" >"$out" 2>&1; then
    echo "property_example_test: $1: $2 passed with a planted bug" >&2
    exit 1
  fi
  grep -q "verdict: fail" "$out"
  grep -m1 -E "^\((LQ|finite MDP), N = " "$out" | tee "$work/$1/case.txt"
  grep -qE "$3" "$work/$1/case.txt"
  awk '/^case.json:$/ {on = 1; next} on {print} on && /^}$/ {exit}' "$out" >"$work/$1/case.json"
  command=$(grep -m1 "^references: natgrad reference" "$out" | sed 's/^references: natgrad //')
  (cd "$work/$1" && "$natgrad" $command >/dev/null)
  echo "$1: shrunk, and accepted by natgrad $command"
}

build correct ""
"$work/correct/build/property_test" | grep -E "OK|passed|%"
build discount 's/discount \*= batch.gamma;/discount *= 1.0;/'
expect_shrunk discount "MyGpomdp.IsUnbiasedOnLqSystems" "n = [12], m = 1"
build first_score 's/score_so_far += scores.col(t);/score_so_far += scores.col(0);/'
expect_shrunk first_score "MyGpomdp.IsUnbiasedOnFiniteMdps" "S = 1, A = 2"
