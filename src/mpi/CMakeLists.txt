# natgrad::mpi: work and its faults shared over the ranks of an MPI job (the experiments' runs;
# natgrad::verify_mpi's batches build on its fault handling).
natgrad_library(mpi ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/mpi/fatal_signal_report.cc natgrad/mpi/lowest_error.cc
          natgrad/mpi/mpi_work_sharing.cc natgrad/mpi/private_communicator.cc
  EXCEPT natgrad/mpi/round_robin.h  # the deal of the pieces, for the distributed classes
  PUBLIC natgrad::math MPI::MPI_CXX
  PRIVATE OpenMP::OpenMP_CXX)
