// Items dealt round robin over K ranks: item i to rank i mod K, as the batch runner and the
// work sharing deal theirs, and gathered back in rank blocks (MPI_Allgatherv).
#ifndef NATGRAD_MPI_ROUND_ROBIN_H_
#define NATGRAD_MPI_ROUND_ROBIN_H_

#include <numeric>
#include <vector>

namespace natgrad::mpi {

// How many of items 0 … n − 1 rank r of K holds: i = r, r + K, … < n.
inline long long RoundRobinCount(long long n, int r, int K) {
  return n > r ? (n - r - 1) / K + 1 : 0;
}

// The displacements of consecutive blocks of `counts` (Allgatherv's displs).
inline std::vector<int> BlockOffsets(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  return offsets;
}

}  // namespace natgrad::mpi

#endif  // NATGRAD_MPI_ROUND_ROBIN_H_
