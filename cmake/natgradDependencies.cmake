# natgrad's dependencies, all from Debian (scripts/packages.txt installs them).
# Eigen, Boost, LAPACK, OpenMP, SuiteSparse, simdjson, nlohmann-json and pugixml (CHOLMOD, the sparse critic solve) are used by
# the libraries, Ceres by the movement primitives (fits to templates, inverse kinematics),
# MuJoCo by the humanoid arm;
# GoogleTest, RapidCheck and Google Benchmark by the tests and benchmarks.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)          # header-only parts: Math, Random, PropertyTree
find_package(OpenMP REQUIRED)             # parallel runs over initial policies and seeds
# Debian's generic libblas/liblapack follow the system's BLAS alternative (OpenBLAS, see
# scripts/packages.txt); without this FindLAPACK prefers ATLAS when it is also installed.
set(BLA_VENDOR Generic)
find_package(LAPACK REQUIRED)              # dgges_: ordered generalized Schur for Riccati
find_package(CHOLMOD REQUIRED)             # SuiteSparse: sparse critic solves
find_package(UMFPACK REQUIRED)             # SuiteSparse: finite-MDP references
find_package(simdjson 3 REQUIRED)         # input files: strict, non-recursive JSON parsing
find_package(nlohmann_json 3 REQUIRED)    # locating a JSON syntax error (line, column)
# The optional components: dmp needs Ceres, arm needs MuJoCo and dmp. Without them natgrad is
# the references, estimators, learners and the harness; the applications (the natgrad program
# and its report), the tests and the benchmarks need both. verify_rapidcheck needs RapidCheck.
if(NATGRAD_BUILD_APPLICATIONS OR NATGRAD_BUILD_TESTS OR NATGRAD_BUILD_BENCHMARKS)
  set(NATGRAD_COMPONENT_DEPENDENCY REQUIRED)
else()
  set(NATGRAD_COMPONENT_DEPENDENCY QUIET)
endif()
find_package(Ceres 2.1 ${NATGRAD_COMPONENT_DEPENDENCY})   # natgrad::dmp: nonlinear least squares
find_package(mujoco 2.2 ${NATGRAD_COMPONENT_DEPENDENCY})  # natgrad::arm: the arm's physics
find_package(rapidcheck ${NATGRAD_COMPONENT_DEPENDENCY})  # natgrad::verify_rapidcheck: generators
if(Ceres_FOUND)
  include(natgradCeresBlas)
endif()
# The Python module (src/python/): pybind11 and NumPy for the interpreter Python3_EXECUTABLE
# (scripts/setup.sh names Debian's, which sees the Debian packages python3-numpy, -pytest, …).
if(NATGRAD_BUILD_PYTHON)
  find_package(Python3 3.9 ${NATGRAD_COMPONENT_DEPENDENCY}
               COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_FOUND)
    find_package(pybind11 2.10 CONFIG ${NATGRAD_COMPONENT_DEPENDENCY})
  endif()
endif()
# MPI (optional, never required): natgrad::mpi, the distributed checks and experiments.
if(NATGRAD_WITH_MPI)
  find_package(MPI 3.0 COMPONENTS CXX QUIET)
endif()
# PETSc (optional, with MPI): natgrad::petsc, GMRES + hypre BoomerAMG for the MDP references.
set(NATGRAD_HAVE_PETSC OFF)
if(NATGRAD_WITH_PETSC AND MPI_CXX_FOUND)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(PETSC QUIET IMPORTED_TARGET PETSc>=3.15)
    set(NATGRAD_HAVE_PETSC ${PETSC_FOUND})
  endif()
endif()
if(NATGRAD_BUILD_APPLICATIONS)
  find_package(pugixml 1.11 REQUIRED)     # CTest JUnit files for the report
endif()
