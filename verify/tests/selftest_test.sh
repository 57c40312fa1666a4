#!/usr/bin/env bash
# natgrad-selftest as a user meets it: the installed program passes on this machine; a natgrad
# built from a copy of the sources whose ScoreEpisode drops its discount (the episodes every LQ
# estimator reads) fails, naming the LQ families and leaving the MDP families (which score
# their episodes elsewhere) passing.
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
"$work/prefix/bin/natgrad-selftest" --cases 100 | tee "$work/installed.txt"
grep -q "natgrad-selftest: passed" "$work/installed.txt"

mkdir "$work/source"
cp -r "$source_dir/CMakeLists.txt" "$source_dir/cmake" "$source_dir/src" "$source_dir/reference" \
      "$source_dir/verify" "$work/source/"
planted="$work/source/src/natgrad/estimators/score_sums.cc"
sed -i '0,/discount \*= gamma/s//discount *= 1.0/' "$planted"
if cmp -s "$planted" "$source_dir/src/natgrad/estimators/score_sums.cc"; then
  echo "selftest_test: the planted defect changed nothing" >&2
  exit 1
fi
cmake -S "$work/source" -B "$work/build" -DNATGRAD_BUILD_TESTS=OFF -DNATGRAD_BUILD_BENCHMARKS=OFF \
      -DNATGRAD_BUILD_APPLICATIONS=OFF -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON \
      -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON >/dev/null
if ! cmake --build "$work/build" --parallel "$(nproc)" --target natgrad_selftest \
     >"$work/build.log" 2>&1; then
  cat "$work/build.log" >&2
  exit 1
fi
status=0
"$work/build/verify/natgrad-selftest" --cases 100 >"$work/planted.txt" || status=$?
grep -E "^(ok|FAIL)|^natgrad-selftest" "$work/planted.txt"
[[ $status -eq 1 ]]
grep -q "^FAIL  lq-finite" "$work/planted.txt"
grep -q "^FAIL  lq-discounted" "$work/planted.txt"
grep -q "^ok    mdp-finite" "$work/planted.txt"
echo "selftest_test: the installed natgrad passes, the one without its discount fails"
