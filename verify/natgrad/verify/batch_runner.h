// Where a verdict's batch estimates are computed. A sample of a verdict (verdict.h) is a matrix
// whose row b is estimate(b), a pure function of b (batch b draws its episodes from streams
// fixed by b and the seed). A runner may compute the rows anywhere — in this process, or spread
// over the ranks of an MPI job (natgrad/verify/mpi/mpi_batch_runner.h) — but must hand every
// caller all rows exactly as estimate(b) returned them, so that every statistic computed from
// the sample, and so the verdict, is the same bits wherever the rows were computed.
#ifndef NATGRAD_VERIFY_BATCH_RUNNER_H_
#define NATGRAD_VERIFY_BATCH_RUNNER_H_

#include <functional>

#include <Eigen/Core>

namespace natgrad::verify {

class BatchRunner {
 public:
  // Row b of the sample: `columns` entries; it throws for an estimate it refuses.
  using RowEstimate = std::function<Eigen::VectorXd(long long batch)>;

  virtual ~BatchRunner() = default;

  // The rows × columns sample, row b = estimate(b).
  // @throws what estimate throws, for the lowest batch that throws (a distributed runner
  //   names where it was computed).
  [[nodiscard]] virtual Eigen::MatrixXd Rows(long long rows, Eigen::Index columns,
                                             const RowEstimate& estimate) const = 0;
};

// Every row in this process, in order: the runner of a verdict without one of its own.
class SerialBatchRunner final : public BatchRunner {
 public:
  [[nodiscard]] Eigen::MatrixXd Rows(long long rows, Eigen::Index columns,
                                     const RowEstimate& estimate) const override;
};

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_BATCH_RUNNER_H_
