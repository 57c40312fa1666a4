# natgrad::petsc: sparse solves by PETSc (GMRES with hypre's BoomerAMG) over MPI ranks.
natgrad_library(petsc ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES petsc_system.cc
  PUBLIC natgrad::math MPI::MPI_CXX PkgConfig::PETSC)
