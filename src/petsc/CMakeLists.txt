# natgrad::petsc: sparse solves by PETSc (GMRES with hypre's BoomerAMG) over MPI ranks.
natgrad_library(petsc ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/petsc/petsc_system.cc
  PUBLIC natgrad::math MPI::MPI_CXX PkgConfig::PETSC)
