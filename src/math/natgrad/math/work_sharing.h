// Where independent pieces of work, indexed first … first + count − 1, are computed: the one
// seam through which an experiment's runs (one per initial policy), a calibration run's verdicts
// and a verdict's batch estimates go to the ranks of an MPI job
// (natgrad/mpi/mpi_work_sharing.h). A piece's result is a string of bytes, its serialisation,
// and a pure function of its index (its random streams are fixed by the index and the seed).
// Whoever computes the pieces must hand every caller all results exactly as the pieces returned
// them, in index order, so that whatever the caller computes from them is the same bits wherever
// they were computed.
#ifndef NATGRAD_MATH_WORK_SHARING_H_
#define NATGRAD_MATH_WORK_SHARING_H_

#include <functional>
#include <string>
#include <vector>

namespace natgrad {

class WorkSharing {
 public:
  using Piece = std::function<std::string(long long index)>;

  // How one process computes its share: on its OpenMP threads (kThreads; `piece` must then be
  // safe to call on several threads at once, each call writing only its own result), or one
  // piece after another in index order (kInOrder: for pieces that run the caller's code, such
  // as an estimator, which need not be thread-safe).
  enum class Threads { kThreads, kInOrder };

  virtual ~WorkSharing() = default;

  // results[i] = piece(first + i) for i = 0 … count − 1, on every caller. `noun` names a piece in
  // errors ("policy 7 …").
  // @throws what piece throws for the lowest index that throws (a distributed implementation
  //   names where it was computed).
  [[nodiscard]] virtual std::vector<std::string> All(long long first, long long count,
                                                     const std::string& noun, const Piece& piece,
                                                     Threads threads) const = 0;
};

}  // namespace natgrad

#endif  // NATGRAD_MATH_WORK_SHARING_H_
