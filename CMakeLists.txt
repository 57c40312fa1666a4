cmake_minimum_required(VERSION 3.23)
project(natgrad VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Verified policy-gradient estimators (Peters, Vijayakumar & Schaal)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)

set(NATGRAD_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(NATGRAD_TOP_LEVEL ON)
endif()
option(NATGRAD_BUILD_TESTS "Build natgrad's tests" ${NATGRAD_TOP_LEVEL})
option(NATGRAD_BUILD_BENCHMARKS "Build natgrad's Google Benchmarks" ${NATGRAD_TOP_LEVEL})
option(NATGRAD_BUILD_APPLICATIONS
       "Build the natgrad program and its convergence report (they need the dmp and arm components)"
       ON)
option(NATGRAD_BUILD_PYTHON "Build the Python module natgrad (it needs pybind11 and NumPy)" ON)
option(NATGRAD_WITH_MPI
       "Build natgrad::mpi and spread natgrad check, learn and report over MPI ranks, when MPI is found" ON)
option(NATGRAD_WITH_PETSC
       "Build natgrad::petsc, the MDP references' PETSc solver, when PETSc and MPI are found" ON)
option(NATGRAD_SANITIZED
       "The build is instrumented by sanitizers (scripts/sanitize.sh): its large-sample statistical tests and verdicts are labelled nightly, not fast"
       OFF)
set(NATGRAD_PROPERTY_CASES 200 CACHE STRING "RapidCheck cases a property program runs")
# A unity build: a target's sources are compiled eight at a time in one compiler call, which
# nearly halves the compile time of the Eigen-heavy layers (docs/benchmarks.md, "Build and
# CI"). So a library file's internal names are unique in its layer, and a test file's helpers
# live in a namespace named after the file. -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
# __FILE__ (assert's and GoogleTest's messages) relative to the source tree: a unity source
# includes its files by absolute path, and an absolute __FILE__ would make every compile of a
# fresh clone in another folder a compiler-cache miss (scripts/compiler_cache.sh).
add_compile_options("-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=")
include(natgradDependencies)

# Compiler warnings for natgrad's own targets only.
add_library(natgrad_warnings INTERFACE)
target_compile_options(natgrad_warnings INTERFACE -Wall -Wextra -Wpedantic)

include(natgradLibrary)
add_subdirectory(src)  # the library's layers under src/, and the applications (src/app/)
add_subdirectory(reference)

if(NATGRAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest 1.12 REQUIRED)
  include(GoogleTest)
endif()
add_subdirectory(verify)  # the public harness; its tests when NATGRAD_BUILD_TESTS
if(NATGRAD_BUILD_PYTHON AND pybind11_FOUND)
  add_subdirectory(src/python)  # the Python module: after verify, whose reaching part it binds
endif()
if(NATGRAD_BUILD_TESTS)
  add_subdirectory(properties)
  if(TARGET natgrad_python AND TARGET natgrad)
    add_subdirectory(verify/python)
  endif()
endif()
if(NATGRAD_BUILD_TESTS AND TARGET natgrad)
  # The main job's build (scripts/main.sh): the natgrad program, natgrad-selftest (whose output
  # the CLI tests check) and the test programs of the GoogleTest suites and properties, for
  # label `fast` less the tests that need more (labels python, mpi); not the benchmarks, the
  # Python module, the MPI suites.
  get_property(programs GLOBAL PROPERTY NATGRAD_VERIFICATION_PROGRAMS)
  if(TARGET natgrad_selftest)
    list(APPEND programs natgrad_selftest)
  endif()
  add_custom_target(natgrad_verification)
  add_dependencies(natgrad_verification natgrad ${programs})
endif()
if(NATGRAD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(natgradInstall)
