#!/usr/bin/env bash
# natgrad without its optional components, as on a machine without Ceres and MuJoCo: the
# library's layers and the harness build and install alone, their CMake package names neither
# dependency, an outside project that asks for `reference verify` builds and runs the custom
# estimator example against it, and asking for the dmp component fails with CMake's message.
set -euo pipefail
source_dir=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
without=(-DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_mujoco=ON)

cmake -S "$source_dir" -B "$work/build" -DNATGRAD_BUILD_TESTS=OFF -DNATGRAD_BUILD_BENCHMARKS=OFF \
      -DNATGRAD_BUILD_APPLICATIONS=OFF "${without[@]}" >/dev/null
cmake --build "$work/build" --parallel "$(nproc)" >/dev/null
cmake --install "$work/build" --prefix "$work/prefix" >/dev/null
package="$work/prefix/lib/cmake/natgrad"
[[ -f "$package/natgradTargets.cmake" && ! -e "$package/natgradDmpTargets.cmake" &&
   ! -e "$package/natgradArmTargets.cmake" ]]
if grep -qiE "ceres|mujoco" "$package"/natgradTargets*.cmake; then
  echo "minimal_install_test: the package names Ceres or MuJoCo" >&2
  exit 1
fi
[[ ! -d "$work/prefix/include/natgrad/dmp" && ! -d "$work/prefix/include/natgrad/arm" &&
   ! -d "$work/prefix/include/natgrad/report" ]]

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
  echo "minimal_install_test: the dmp component was found without Ceres" >&2
  exit 1
fi
grep -q "dmp" "$work/wants_dmp.log"
echo "minimal_install_test: reference + verify without Ceres and MuJoCo: built, installed, used"
