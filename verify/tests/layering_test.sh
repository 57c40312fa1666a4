#!/usr/bin/env bash
# The layering of cmake/layers.txt, enforced twice. The source check passes on the tree and
# fails on a copy of it with planted violations: an estimator including a reference (an arrow
# from the estimators to their ground truth), a rollout header including an estimator (an arrow
# up), an experiment including the report (up, among the applications), and a second folder
# for one layer. The build refuses a link line that the table does not allow: natgrad
# configured with the estimators linking the references fails, naming the row.
#   layering_test.sh SOURCE_DIR
set -euo pipefail
repo=$1
check="$repo/scripts/check_layering.sh"
"$check" "$repo"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
plant() {  # plant <description> <command run in the copy>: the check must fail, naming it
  rm -rf "$work/tree" && mkdir -p "$work/tree/verify" "$work/tree/cmake"
  cp -r "$repo/src" "$repo/reference" "$work/tree/" && cp -r "$repo/verify/natgrad" "$work/tree/verify/" &&
    cp "$repo/cmake/layers.txt" "$work/tree/cmake/"
  (cd "$work/tree" && eval "$2")
  if "$check" "$work/tree" 2>"$work/err"; then
    echo "layering_test: the check passed with $1" >&2
    exit 1
  fi
  grep -q "$3" "$work/err" || { echo "layering_test: no '$3' in:" >&2; cat "$work/err" >&2; exit 1; }
}
plant "an estimator including a reference" \
  'echo "#include \"natgrad/reference/finite_mdp_reference.h\"" >> src/estimators/natgrad/estimators/likelihood_ratio.cc' \
  "likelihood_ratio.cc:[0-9]*: layer 'estimators' may not include natgrad/reference/"
plant "rollout including an estimator" \
  'sed -i "s|#include \"natgrad/rollout/scored_episode.h\"|#include \"natgrad/estimators/score_sums.h\"|" src/rollout/natgrad/rollout/mdp_sampler.h' \
  "mdp_sampler.h:[0-9]*: layer 'rollout' may not include natgrad/estimators/"
plant "an experiment including the report" \
  'echo "#include \"app/report/report.h\"" >> src/app/experiments/footnote_two.cc' \
  "footnote_two.cc:[0-9]*: layer 'experiments' may not include app/report/"
plant "a second folder for the model" 'mkdir -p verify/natgrad/model' \
  "verify/natgrad/model: a second folder for natgrad/model/"

mkdir "$work/linked"
cp -r "$repo/CMakeLists.txt" "$repo/cmake" "$repo/src" "$repo/reference" "$repo/verify" "$work/linked/"
sed -i 's|PUBLIC natgrad::rollout$|PUBLIC natgrad::rollout natgrad::reference|' \
  "$work/linked/src/estimators/CMakeLists.txt"
if cmake -S "$work/linked" -B "$work/linked/build" -DNATGRAD_BUILD_TESTS=OFF \
     -DNATGRAD_BUILD_BENCHMARKS=OFF -DNATGRAD_BUILD_APPLICATIONS=OFF -DNATGRAD_BUILD_PYTHON=OFF \
     >"$work/linked.log" 2>&1; then
  echo "layering_test: the build configured the estimators linking the references" >&2
  exit 1
fi
grep -q "natgrad_estimators may not link natgrad::reference" "$work/linked.log" ||
  { echo "layering_test: no refusal in:" >&2; cat "$work/linked.log" >&2; exit 1; }
echo "layering_test: 4 planted includes and 1 planted link refused"
