#include "natgrad/math/sparse_solve.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/math/regularised_solve.h"
#include "natgrad/rollout/random_stream.h"
#include "support/matrix_expect.h"

namespace natgrad {
namespace sparse_solve_test {

// Σ φφᵀ over 3 000 sparse feature vectors of dimension 400 with 4 active features each (as a
// tile coding gives): sparse, symmetric positive definite. Seed 101.
Eigen::SparseMatrix<double> SparseNormalMatrix(int samples, RandomEngine& engine) {
  const int d = 400;
  std::vector<Eigen::Triplet<double>> entries;
  for (int s = 0; s < samples; ++s) {
    int active[4];
    for (int& a : active) a = static_cast<int>(engine() % d);
    const Eigen::VectorXd values = StandardNormalVector(4, engine);
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) entries.emplace_back(active[i], active[j], values(i) * values(j));
    }
  }
  Eigen::SparseMatrix<double> A(d, d);
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

TEST(SparseSolve, AgreesWithTheDenseSolve) {
  RandomEngine engine = RandomStream(101, 0);
  const Eigen::SparseMatrix<double> A = SparseNormalMatrix(3000, engine);
  const Eigen::VectorXd b = StandardNormalVector(400, engine);
  const RegularisedSolution sparse = SparseRegularisedSolve(A, b);
  const RegularisedSolution dense = RegularisedSolve(Eigen::MatrixXd(A), b);
  ASSERT_EQ(dense.regularisation, 0.0);
  EXPECT_EQ(sparse.regularisation, 0.0);
  EXPECT_MATRICES_NEAR(sparse.x, dense.x, 1e-8);
  // The power-iteration estimate of κ against the SVD's (leading digit).
  EXPECT_NEAR(sparse.condition_number / dense.condition_number, 1.0, 0.5);
}

TEST(SparseSolve, RegularisesASemiDefiniteSystemAndReportsIt) {
  // 50 samples cannot span 400 features: A is singular; the ridge makes it solvable.
  RandomEngine engine = RandomStream(102, 0);
  const Eigen::SparseMatrix<double> A = SparseNormalMatrix(50, engine);
  const RegularisedSolution s = SparseRegularisedSolve(A, Eigen::VectorXd::Ones(400));
  EXPECT_GT(s.regularisation, 0.0);
  EXPECT_TRUE(s.x.allFinite());
}

TEST(SparseSolve, RefusesMismatchedSizes) {
  Eigen::SparseMatrix<double> A(3, 3);
  A.setIdentity();
  EXPECT_THROW(SparseRegularisedSolve(A, Eigen::VectorXd::Ones(2)), std::invalid_argument);
}

}  // namespace sparse_solve_test
}  // namespace natgrad
