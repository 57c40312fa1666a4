// This process's rank in MPI_COMM_WORLD and the world's size, for the suites run under mpirun.
#ifndef NATGRAD_TESTS_SUPPORT_MPI_WORLD_H_
#define NATGRAD_TESTS_SUPPORT_MPI_WORLD_H_

#include <mpi.h>

namespace natgrad::testing {

inline int Rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

inline int Size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

}  // namespace natgrad::testing

#endif  // NATGRAD_TESTS_SUPPORT_MPI_WORLD_H_
