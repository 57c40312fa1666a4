// The MPI suites' main: MPI initialised around the GoogleTest run (funnelled threads: the work
// sharing computes a rank's pieces on its OpenMP threads), every rank running every test.
#include <mpi.h>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  MPI_Finalize();
  return failed;
}
