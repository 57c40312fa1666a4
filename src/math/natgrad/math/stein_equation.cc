#include "natgrad/math/stein_equation.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

struct Block {
  Eigen::Index start, size;  // a 1×1 or 2×2 diagonal block of the quasi-triangular T
};

std::vector<Block> DiagonalBlocks(const Eigen::MatrixXd& T) {
  std::vector<Block> blocks;
  for (Eigen::Index k = 0; k < T.rows();) {
    const Eigen::Index size = (k + 1 < T.rows() && T(k + 1, k) != 0.0) ? 2 : 1;
    blocks.push_back({k, size});
    k += size;
  }
  return blocks;
}

// Solves Y − T_ii Y T_jjᵀ = rhs for a block of at most 2×2 through its Kronecker form
// (I − T_jj ⊗ T_ii) vec Y = vec rhs (column-major vec).
Eigen::MatrixXd SolveSmallStein(const Eigen::MatrixXd& Tii, const Eigen::MatrixXd& Tjj,
                                const Eigen::MatrixXd& rhs) {
  const Eigen::Index p = Tii.rows(), q = Tjj.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Identity(p * q, p * q);
  for (Eigen::Index a = 0; a < q; ++a) {
    for (Eigen::Index b = 0; b < q; ++b) M.block(a * p, b * p, p, p) -= Tjj(a, b) * Tii;
  }
  const Eigen::VectorXd y =
      M.fullPivLu().solve(Eigen::Map<const Eigen::VectorXd>(rhs.data(), p * q));
  return Eigen::Map<const Eigen::MatrixXd>(y.data(), p, q);
}

double SpectralRadiusOfSchur(const Eigen::MatrixXd& T) {
  double rho = 0.0;
  for (const Block& b : DiagonalBlocks(T)) {
    const auto D = T.block(b.start, b.start, b.size, b.size);
    // |λ|² of a 2×2 block with complex eigenvalues is its determinant.
    const double modulus = b.size == 1 ? std::abs(D(0, 0))
                                       : std::sqrt(std::abs(D(0, 0) * D(1, 1) - D(0, 1) * D(1, 0)));
    rho = std::max(rho, modulus);
  }
  return rho;
}

}  // namespace

double SpectralRadius(const Eigen::MatrixXd& F) { return F.eigenvalues().cwiseAbs().maxCoeff(); }

SteinSolution SolveStein(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C) {
  RequireShape("F", F, F.rows(), F.rows());
  RequireShape("C", C, F.rows(), F.rows());
  RequireFinite("F", F);
  RequireSymmetric("C", C);
  const Eigen::Index n = F.rows();

  const Eigen::RealSchur<Eigen::MatrixXd> schur(F);
  const Eigen::MatrixXd& T = schur.matrixT();
  const Eigen::MatrixXd& U = schur.matrixU();
  const double rho = SpectralRadiusOfSchur(T);
  if (!(rho < 1.0)) {
    throw std::invalid_argument(
        "Stein equation X = F X Fᵀ + C needs spectral radius ρ(F) < 1, "
        "got ρ(F) = " +
        FormatNumber(rho));
  }

  // Y = T Y Tᵀ + Ĉ with Ĉ = UᵀCU. For block (i, j), with row/column blocks k ≥ i, l ≥ j:
  //   Y_ij − T_ii Y_ij T_jjᵀ = Ĉ_ij + Σ_{(k,l)≠(i,j)} T_ik Y_kl T_jlᵀ.
  // Rows below block i are solved first; R = Σ_{k>i} T_ik Y_k· is formed once per block row.
  const Eigen::MatrixXd Chat = U.transpose() * C * U;
  Eigen::MatrixXd Y = Eigen::MatrixXd::Zero(n, n);
  const std::vector<Block> blocks = DiagonalBlocks(T);
  for (auto bi = blocks.rbegin(); bi != blocks.rend(); ++bi) {
    const Eigen::Index si = bi->start, zi = bi->size, ti = si + zi;
    const Eigen::MatrixXd Tii = T.block(si, si, zi, zi);
    const Eigen::MatrixXd Rrow = T.block(si, ti, zi, n - ti) * Y.bottomRows(n - ti);
    for (auto bj = blocks.rbegin(); bj != blocks.rend(); ++bj) {
      const Eigen::Index sj = bj->start, zj = bj->size, tj = sj + zj;
      const Eigen::MatrixXd Tjj = T.block(sj, sj, zj, zj);
      // Z_il = Σ_{k≥i} T_ik Y_kl for the columns l > j, already known.
      const Eigen::MatrixXd Z = Tii * Y.block(si, tj, zi, n - tj) + Rrow.rightCols(n - tj);
      const Eigen::MatrixXd rhs = Chat.block(si, sj, zi, zj) +
                                  Z * T.block(sj, tj, zj, n - tj).transpose() +
                                  Rrow.block(0, sj, zi, zj) * Tjj.transpose();
      Y.block(si, sj, zi, zj) = SolveSmallStein(Tii, Tjj, rhs);
    }
  }

  Eigen::MatrixXd X = U * Y * U.transpose();
  X = 0.5 * (X + X.transpose()).eval();
  const double scale = std::max({X.norm(), C.norm(), 1e-300});
  const double residual = (X - F * X * F.transpose() - C).norm() / scale;
  return {std::move(X), rho, residual};
}

}  // namespace natgrad
