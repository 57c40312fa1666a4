#include "natgrad/reference/open_loop_lq_reference.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "natgrad/math/matrix_checks.h"

namespace natgrad::reference {
namespace {

void Validate(const OpenLoopLqProblem& p) {
  const Eigen::Index n = p.A.rows(), N = p.Phi.rows();
  if (n == 0 || N == 0 || p.Phi.cols() == 0 || p.L.cols() == 0) {
    throw std::invalid_argument(
        "an open-loop LQ problem needs a state, inputs, features and "
        "an exploration factor");
  }
  RequireShape("A", p.A, n, n);
  RequireShape("B", p.B, n, 1);
  RequireShape("s0", p.s0, n, 1);
  RequireShape("L", p.L, N, p.L.cols());
  RequireShape("Q", p.Q, n, n);
  RequireShape("Q_N", p.Q_N, n, n);
  RequireFinite("A", p.A);
  RequireFinite("B", p.B);
  RequireFinite("s0", p.s0);
  RequireFinite("Phi", p.Phi);
  RequireFinite("L", p.L);
  RequirePositiveSemidefinite("Q", p.Q);
  RequirePositiveSemidefinite("Q_N", p.Q_N);
}

}  // namespace

OpenLoopLqReference::OpenLoopLqReference(const OpenLoopLqProblem& problem) : problem_(problem) {
  Validate(problem_);
  const Eigen::Index n = problem_.A.rows(), N = problem_.Phi.rows();
  // G (nN × N): block row k − 1 holds A^{k−1−j}B for j < k.
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n * N, N);
  Eigen::VectorXd s_free(n * N);
  Eigen::VectorXd s = problem_.s0;
  for (Eigen::Index k = 1; k <= N; ++k) {
    s = problem_.A * s;
    s_free.segment(n * (k - 1), n) = s;
    G.block(n * (k - 1), k - 1, n, 1) = problem_.B;
    if (k > 1) {
      G.block(n * (k - 1), 0, n, k - 1) = problem_.A * G.block(n * (k - 2), 0, n, k - 1);
    }
  }
  // M ↦ Q̄M with Q̄ = blkdiag(Q, …, Q, Q + Q_N), by blocks.
  const auto weigh = [&](const Eigen::MatrixXd& M) {
    Eigen::MatrixXd out = M;
    for (Eigen::Index k = 0; k < N; ++k) {
      out.middleRows(n * k, n) =
          (k + 1 == N ? problem_.Q + problem_.Q_N : problem_.Q) * M.middleRows(n * k, n);
    }
    return out;
  };
  const Eigen::MatrixXd GPhi = G * problem_.Phi, GL = G * problem_.L;
  H_ = 2.0 * GPhi.transpose() * weigh(GPhi);
  b_ = 2.0 * GPhi.transpose() * weigh(s_free);
  c_ = s_free.dot(weigh(s_free).col(0));
  exploration_cost_ = (GL.transpose() * weigh(GL)).trace();

  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(problem_.L);
  if (qr.rank() < problem_.L.cols()) {
    throw std::invalid_argument(
        "exploration factor L (" + std::to_string(N) + "x" + std::to_string(problem_.L.cols()) +
        ") must have full column rank, has rank " + std::to_string(qr.rank()));
  }
  const Eigen::MatrixXd LpPhi = qr.solve(problem_.Phi);  // L⁺Φ
  const double residual = (problem_.L * LpPhi - problem_.Phi).norm();
  if (residual > 1e-8 * std::max(1.0, problem_.Phi.norm())) {
    throw std::invalid_argument(
        "features Phi leave the span of the exploration factor L "
        "(residual " +
        FormatNumber(residual) + "): the exploration cannot identify w");
  }
  F_ = LpPhi.transpose() * LpPhi;
}

double OpenLoopLqReference::J(const Eigen::VectorXd& w) const {
  RequireShape("w", w, parameter_count(), 1);
  return 0.5 * w.dot(H_ * w) + b_.dot(w) + c_ + exploration_cost_;
}

Eigen::VectorXd OpenLoopLqReference::Gradient(const Eigen::VectorXd& w) const {
  RequireShape("w", w, parameter_count(), 1);
  return H_ * w + b_;
}

Eigen::VectorXd OpenLoopLqReference::NaturalGradient(const Eigen::VectorXd& w) const {
  return F_.ldlt().solve(Gradient(w));
}

Eigen::VectorXd OpenLoopLqReference::Minimiser() const {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(H_);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) {
    throw std::invalid_argument(
        "the cost Hessian H is singular: the features do not all "
        "change the cost");
  }
  return -ldlt.solve(b_);
}

Eigen::MatrixXd OpenLoopLqReference::MeanStates(const Eigen::VectorXd& w) const {
  RequireShape("w", w, parameter_count(), 1);
  const Eigen::VectorXd u = problem_.Phi * w;
  Eigen::MatrixXd states(u.size(), problem_.A.rows());
  Eigen::VectorXd s = problem_.s0;
  for (Eigen::Index k = 0; k < u.size(); ++k) {
    s = problem_.A * s + problem_.B * u(k);
    states.row(k) = s.transpose();
  }
  return states;
}

}  // namespace natgrad::reference
