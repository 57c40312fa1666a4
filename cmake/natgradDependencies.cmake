# The design card's dependencies, all from Debian (scripts/packages.txt installs them).
# Eigen, Boost and LAPACK are used by the libraries built today; GoogleTest and RapidCheck by
# the tests; SuiteSparse (sparse critics, discrete MDPs) and Ceres (movement-primitive fits)
# by the later parts of the design, found here so that a missing package fails at configure.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)          # header-only parts: Math, Random, PropertyTree
find_package(OpenMP REQUIRED)             # parallel runs over initial policies and seeds
find_package(LAPACK REQUIRED)              # dgges_: ordered generalized Schur for Riccati
find_package(CHOLMOD REQUIRED)             # SuiteSparse
find_package(Ceres 2.1 REQUIRED)
