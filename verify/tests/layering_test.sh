#!/usr/bin/env bash
# The layering check passes on the tree and fails on a copy of it with planted violations: an
# estimator including a reference (an arrow from the estimators to their ground truth), a
# rollout header including an estimator (an arrow up), and a second folder for one layer.
set -euo pipefail
repo=$1
check="$repo/scripts/check_layering.sh"
"$check" "$repo"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
plant() {  # plant <description> <command run in the copy>: the check must fail, naming it
  rm -rf "$work/tree" && mkdir -p "$work/tree/verify"
  cp -r "$repo/src" "$repo/reference" "$work/tree/" && cp -r "$repo/verify/natgrad" "$work/tree/verify/"
  (cd "$work/tree" && eval "$2")
  if "$check" "$work/tree" 2>"$work/err"; then
    echo "layering_test: the check passed with $1" >&2
    exit 1
  fi
  grep -q "$3" "$work/err" || { echo "layering_test: no '$3' in:" >&2; cat "$work/err" >&2; exit 1; }
}
plant "an estimator including a reference" \
  'echo "#include \"natgrad/reference/finite_mdp_reference.h\"" >> src/natgrad/estimators/likelihood_ratio.cc' \
  "likelihood_ratio.cc:[0-9]*: layer 'estimators' may not include natgrad/reference/"
plant "rollout including an estimator" \
  'sed -i "s|#include \"natgrad/rollout/scored_episode.h\"|#include \"natgrad/estimators/score_sums.h\"|" src/natgrad/rollout/mdp_sampler.h' \
  "mdp_sampler.h:[0-9]*: layer 'rollout' may not include natgrad/estimators/"
plant "a second folder for the model" 'mkdir -p verify/natgrad/model' \
  "verify/natgrad/model: a second folder for natgrad/model/"
echo "layering_test: 3 planted violations refused"
