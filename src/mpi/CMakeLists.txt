# natgrad::mpi: work and its faults shared over the ranks of an MPI job (an experiment's runs, a
# calibration run's verdicts, a verdict's batches): MpiWorkSharing is its one public class.
natgrad_library(mpi ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/mpi/fatal_signal_report.cc natgrad/mpi/lowest_error.cc
          natgrad/mpi/mpi_work_sharing.cc natgrad/mpi/private_communicator.cc
  EXCEPT natgrad/mpi/fatal_signal_report.h natgrad/mpi/lowest_error.h
         natgrad/mpi/private_communicator.h  # MpiWorkSharing's own
  PUBLIC natgrad::math MPI::MPI_CXX
  PRIVATE OpenMP::OpenMP_CXX)
