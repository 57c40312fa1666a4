#!/usr/bin/env bash
# natgrad without its optional components, as on a machine without Ceres and MuJoCo, from this
# build tree's objects (nothing of natgrad compiled again):
#   * natgrad's build configures with Ceres and MuJoCo hidden and its applications, tests and
#     benchmarks off, and offers then no dmp, arm or application target;
#   * the install component `core` (the library's layers and the harness) alone installs no
#     header of dmp, arm, the experiments or the report, and its CMake package names neither
#     dependency;
#   * an outside project that asks for `reference verify` builds and runs the custom-estimator
#     example against it with Ceres and MuJoCo hidden, and asking for dmp fails naming it.
#   minimal_install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build_dir=$1 source_dir=$2
source "$(dirname "${BASH_SOURCE[0]}")/build_directory.sh" "$build_dir" minimal_install
without=(-DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON)
fail() { echo "minimal_install_test: $*" >&2; exit 1; }

cmake -S "$source_dir" -B "$work/configured" -DNATGRAD_BUILD_TESTS=OFF -DNATGRAD_BUILD_BENCHMARKS=OFF \
      -DNATGRAD_BUILD_APPLICATIONS=OFF "${without[@]}" >/dev/null
cmake --build "$work/configured" --target help >"$work/targets.txt"
grep -q "natgrad_verify$" "$work/targets.txt" || fail "no natgrad_verify target without Ceres"
if grep -qE "natgrad_(dmp|arm|experiments|report|verify_reaching)$|^\.\.\. natgrad$" \
     "$work/targets.txt"; then
  fail "a target that needs Ceres or MuJoCo is configured without them"
fi

cmake --install "$build_dir" --component core --prefix "$work/prefix" >/dev/null
package="$work/prefix/lib/cmake/natgrad"
[[ -f "$package/natgradTargets.cmake" ]] || fail "no natgradTargets.cmake"
for optional in Dmp Arm Rapidcheck Mpi Petsc; do
  [[ ! -e "$package/natgrad${optional}Targets.cmake" ]] || fail "core installs natgrad${optional}Targets"
done
if grep -qiE "ceres|mujoco" "$package"/natgradTargets*.cmake; then
  fail "the package names Ceres or MuJoCo"
fi
for layer in dmp arm report experiments; do
  [[ ! -e "$work/prefix/include/natgrad/$layer" ]] || fail "core installs natgrad/$layer/"
done
[[ -f "$work/prefix/include/natgrad/verify/verify_unbiased.h" ]] || fail "no harness header"
[[ ! -e "$work/prefix/include/natgrad/io/json_reader.h" ]] || fail "a private header is installed"

cmake -S "$source_dir/docs/examples/custom_estimator" -B "$work/example" \
      -DCMAKE_PREFIX_PATH="$work/prefix" "${without[@]}" >/dev/null
cmake --build "$work/example" >/dev/null
"$work/example/custom_estimator" >/dev/null

mkdir "$work/wants_dmp"
cat >"$work/wants_dmp/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(wants_dmp LANGUAGES CXX)
find_package(natgrad REQUIRED COMPONENTS dmp)
CMAKE
if cmake -S "$work/wants_dmp" -B "$work/wants_dmp/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
         "${without[@]}" >"$work/wants_dmp.log" 2>&1; then
  fail "the dmp component was found without Ceres"
fi
grep -q "dmp" "$work/wants_dmp.log"
echo "minimal_install_test: reference + verify without Ceres and MuJoCo: configured, installed, used"
