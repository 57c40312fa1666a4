#include "natgrad/math/sparse_lu.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/LU>
#include <gtest/gtest.h>
#include <umfpack.h>

#include "natgrad/rollout/random_stream.h"
#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace sparse_lu_test {

constexpr double kRoundOff = 1e-12;  // n = 200, κ ≈ 10 by the diagonal shift below

// A non-symmetric sparse matrix: a shifted diagonal and about 5 random entries a row, with row
// `empty_row` (if any) left out. Provenance: RandomStream(7, 0).
Eigen::SparseMatrix<double> RandomSparse(int n, int empty_row = -1) {
  RandomEngine engine = RandomStream(7, 0);
  std::uniform_int_distribution<int> column(0, n - 1);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i) {
    if (i == empty_row) continue;
    entries.emplace_back(i, i, 6.0);
    for (int e = 0; e < 5; ++e) entries.emplace_back(i, column(engine), value(engine));
  }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(entries.begin(), entries.end());
  return M;
}

TEST(SparseLu, SolvesTheSystemAndItsTransposeWithOneFactorisation) {
  const Eigen::SparseMatrix<double> M = RandomSparse(200);
  const Eigen::MatrixXd dense(M);
  ASSERT_GT((dense - dense.transpose()).norm(), 1.0);  // a transposition mistake would show
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(200, -1.0, 2.0);
  const SparseLu lu(M, "the test matrix");
  EXPECT_MATRICES_NEAR(lu.Solve(b), dense.partialPivLu().solve(b), kRoundOff);
  EXPECT_MATRICES_NEAR(lu.SolveTransposed(b), dense.transpose().partialPivLu().solve(b), kRoundOff);
}

std::string MessageOf(const Eigen::SparseMatrix<double>& M) {
  return testing::RefusalOf([&] { const SparseLu lu(M, "the test matrix"); });
}

TEST(SparseLu, RefusesASingularMatrixNamingIt) {
  const std::string message = MessageOf(RandomSparse(20, 3));
  EXPECT_NE(message.find("the test matrix"), std::string::npos) << message;
  EXPECT_NE(message.find("singular"), std::string::npos) << message;
}

TEST(SparseLu, RefusesANonSquareMatrixAndAWrongRightHandSide) {
  EXPECT_NE(MessageOf(Eigen::SparseMatrix<double>(3, 4)).find("3x4, not square"),
            std::string::npos);
  const SparseLu lu(RandomSparse(5), "the test matrix");
  EXPECT_THROW(lu.Solve(Eigen::VectorXd::Ones(4)), std::invalid_argument);
  EXPECT_THROW(lu.SolveTransposed(Eigen::VectorXd::Ones(6)), std::invalid_argument);
}

// UMFPACK's 32-bit interface on the same matrix, solving M x = b: what SparseLu called before it
// took the 64-bit one (which the 32-bit one's int workspace counts could not serve at 4·10⁶
// gridworld states).
Eigen::VectorXd Solve32(Eigen::SparseMatrix<double> M, const Eigen::VectorXd& b) {
  M.makeCompressed();
  const int n = static_cast<int>(M.rows());
  void *symbolic = nullptr, *numeric = nullptr;
  EXPECT_EQ(umfpack_di_symbolic(n, n, M.outerIndexPtr(), M.innerIndexPtr(), M.valuePtr(), &symbolic,
                                nullptr, nullptr),
            UMFPACK_OK);
  EXPECT_EQ(umfpack_di_numeric(M.outerIndexPtr(), M.innerIndexPtr(), M.valuePtr(), symbolic,
                               &numeric, nullptr, nullptr),
            UMFPACK_OK);
  Eigen::VectorXd x(n);
  EXPECT_EQ(umfpack_di_solve(UMFPACK_A, M.outerIndexPtr(), M.innerIndexPtr(), M.valuePtr(),
                             x.data(), b.data(), numeric, nullptr, nullptr),
            UMFPACK_OK);
  umfpack_di_free_symbolic(&symbolic);
  umfpack_di_free_numeric(&numeric);
  return x;
}

TEST(SparseLu, ItsSixtyFourBitIndicesGiveTheThirtyTwoBitInterfacesResults) {
  const Eigen::SparseMatrix<double> M = RandomSparse(2000);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(2000, -1.0, 2.0);
  // The two interfaces order some operations differently: equal to round-off (7e-18 here,
  // bit for bit on the gridworld references of 900 and 9·10⁴ states).
  EXPECT_MATRICES_NEAR(SparseLu(M, "random").Solve(b), Solve32(M, b), kRoundOff);
}

}  // namespace sparse_lu_test
}  // namespace natgrad::reference
