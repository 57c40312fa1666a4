// Entries of an estimate that are exact affine functions of others: a constant F_ηη, one
// action's gain block proportional to another's, a score confined to fewer directions than θ
// has, a structural zero. Their covariance is singular, so T² cannot test them; they are found
// by a rank-revealing QR of the centred sample (pivots below 1e-9 of the largest count as
// dependence; if no entry spreads by more than 1e-10 of the values' norm, all are constants),
// the rest is tested, and the target must obey the same relations.
#ifndef NATGRAD_VERIFY_DEPENDENT_ENTRIES_H_
#define NATGRAD_VERIFY_DEPENDENT_ENTRIES_H_

#include <vector>

#include <Eigen/Core>

namespace natgrad::verify {

struct EntryDependence {
  std::vector<Eigen::Index> independent;  // a linearly independent set, in index order
  std::vector<Eigen::Index> dependent;    // every other entry, in index order
  // Row j: x_dependent[j] − x̄_dependent[j] = coefficients.row(j)·(x_independent − x̄_independent)
  // in every sample.
  Eigen::MatrixXd coefficients;
  Eigen::VectorXd mean;  // x̄ of the sample

  // The value the relations give dependent entry j when the independent ones take their
  // values in `x` (a full vector).
  [[nodiscard]] double Predict(std::size_t j, const Eigen::VectorXd& x) const;
  // The first dependent entry whose relation `x` breaks by more than 1e-8·max(1, |x_k|), as
  // an index into x; −1 if it obeys them all.
  [[nodiscard]] Eigen::Index FirstBrokenRelation(const Eigen::VectorXd& x) const;
};

// Rows of `samples` are the draws. @throws std::invalid_argument if there are fewer than 2.
[[nodiscard]] EntryDependence FindEntryDependence(const Eigen::MatrixXd& samples);

// The columns `indices` of `samples`, and the entries `indices` of a vector.
[[nodiscard]] Eigen::MatrixXd SelectColumns(const Eigen::MatrixXd& samples,
                                            const std::vector<Eigen::Index>& indices);
[[nodiscard]] Eigen::VectorXd SelectEntries(const Eigen::VectorXd& x,
                                            const std::vector<Eigen::Index>& indices);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_DEPENDENT_ENTRIES_H_
