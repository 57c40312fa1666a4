# natgrad::mpi: work and its faults shared over the ranks of an MPI job (the experiments' runs;
# natgrad::verify_mpi's batches build on its fault handling).
natgrad_library(mpi ROOT "${PROJECT_SOURCE_DIR}/src"
  SOURCES fatal_signal_report.cc lowest_error.cc mpi_work_sharing.cc private_communicator.cc
  EXCEPT natgrad/mpi/round_robin.h  # the deal of the pieces, for the distributed classes
  PUBLIC natgrad::math MPI::MPI_CXX
  PRIVATE OpenMP::OpenMP_CXX)
