#include "natgrad/verify/batch_runner.h"

namespace natgrad::verify {

Eigen::MatrixXd SerialBatchRunner::Rows(long long rows, Eigen::Index columns,
                                        const RowEstimate& estimate) const {
  Eigen::MatrixXd sample(rows, columns);
  for (long long b = 0; b < rows; ++b) sample.row(b) = estimate(b).transpose();
  return sample;
}

}  // namespace natgrad::verify
