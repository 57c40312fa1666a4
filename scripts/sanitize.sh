#!/usr/bin/env bash
# The tests on an AddressSanitizer + UndefinedBehaviorSanitizer build of natgrad, in
# build-sanitize/: any memory error, leak or undefined behaviour report fails the run (UBSan does
# not recover). CI runs the default after the README's test command (docs/verification.md,
# "The sanitizer stage"):
#   scripts/sanitize.sh            label `fast` at small sample sizes: every unit and shell test,
#                                  at 20 cases the properties that drive readers, writers,
#                                  sparse solvers and the estimators' loops (MEMORY in
#                                  properties/CMakeLists.txt), the large-sample statistical
#                                  programs and verdicts left out (label `nightly` in this tree)
#   scripts/sanitize.sh --nightly  labels `fast` and `nightly` at the full sizes: every property
#                                  at 200 cases, the statistical programs and verdicts
# Left out in both: the install tests (label `install`: packaging, their outside projects built
# without the sanitizers), valgrind's (label `memcheck`) and the Google Benchmarks.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cases=20 labels=fast every_property=OFF
case ${1:-} in
  "") ;;
  --nightly) cases=200 labels="fast|nightly" every_property=ON ;;
  *) echo "sanitize.sh: unknown argument '$1' (the one option is --nightly)" >&2; exit 2 ;;
esac
"$repo/scripts/install_packages.sh"
source "$repo/scripts/compiler_cache.sh"
# A new build tree is a Ninja one: it compiles a target's objects while the libraries it links
# are still being built, where Make waits for them (an existing tree keeps its generator).
export CMAKE_GENERATOR=${CMAKE_GENERATOR:-Ninja}

# A Debug build at -O1 -g1: quick to build on 2 cores, line numbers in reports, asserts kept.
# The Python module is built too, and its tests run in Debian's interpreter with the sanitizers'
# runtimes preloaded (verify/python/CMakeLists.txt). Left out: MPI (Open MPI's own allocations
# at MPI_Init are reported as leaks; the build without MPI runs the natgrad program's
# single-process job instead).
# Under AddressSanitizer Eigen switches to its own aligned allocator (it stores the malloc
# pointer before each block); Ceres's prebuilt library exports Eigen functions that use plain
# malloc and free, and a block allocated by one and freed by the other is a heap overflow.
# glibc's malloc is 16-byte aligned, all Eigen needs without AVX: keep the one allocator.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
flags+=" -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
cmake -S "$repo" -B "$repo/build-sanitize" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DNATGRAD_BUILD_BENCHMARKS=OFF \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DNATGRAD_WITH_MPI=OFF -DNATGRAD_SANITIZED=ON \
  -DNATGRAD_PROPERTY_CASES="$cases" -DNATGRAD_SANITIZE_EVERY_PROPERTY=$every_property >&2
cmake --build "$repo/build-sanitize" --parallel "$(nproc)" >&2

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$repo/build-sanitize" --label-regex "$labels" --output-on-failure \
  --parallel "$(nproc)"
