#!/usr/bin/env bash
# Installs natgrad from the build tree into a temporary prefix, then configures, builds and
# runs every example under docs/examples that is a CMake project against it, as an outside
# project would: find_package(natgrad REQUIRED) and nothing from the source tree. Each example
# exits 0 when what it shows holds; the consumer must print the cart-pole's J; the MPI example
# (distributed, when natgrad has its MPI and PETSc components) runs on 3 ranks. The property
# example runs 25 cases a property here (property_example runs 200, and plants bugs).
set -euo pipefail
export RC_PARAMS="seed=20261214 max_success=25"
build_dir=$1
examples_dir=$2
source "$(dirname "${BASH_SOURCE[0]}")/build_directory.sh" "$build_dir" installed_examples
cmake --install "$build_dir" --prefix "$work/prefix" >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
built=0
for example in "$examples_dir"/*/; do
  [[ -f "$example/CMakeLists.txt" ]] || continue
  name=$(basename "$example")
  run=("$work/$name/$name")
  if [[ $name == distributed ]]; then
    # The MPI example needs the components natgrad builds when MPI and PETSc are found.
    if [[ ! -f $(echo "$work"/prefix/lib*/cmake/natgrad/natgradPetscTargets.cmake) ]]; then
      echo "== $name: skipped (natgrad was built without MPI and PETSc)"
      continue
    fi
    run=(mpiexec --oversubscribe -n 3 "${run[@]}")
  fi
  cmake -S "$example" -B "$work/$name" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
  cmake --build "$work/$name" >/dev/null
  echo "== $name"
  "${run[@]}" | tee "$work/$name.txt"
  built=$((built + 1))
done
grep -q "J = 75.6525" "$work/consumer.txt"
echo "examples built and run against the installed natgrad: $built"
[[ $built -ge 3 ]]
