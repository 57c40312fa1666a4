#include "natgrad/model/parameterised_gaussian_policy.h"

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

ParameterisedGaussianPolicy::ParameterisedGaussianPolicy(
    Eigen::MatrixXd K, Eigen::MatrixXd covariance, Eigen::MatrixXd gain_jacobian,
    std::vector<Eigen::MatrixXd> covariance_derivatives) {
  auto state = std::make_shared<State>();
  State& s = *state;
  s.K = std::move(K);
  s.covariance = std::move(covariance);
  s.gain_jacobian = std::move(gain_jacobian);
  s.derivatives = std::move(covariance_derivatives);
  if (s.K.size() == 0) throw std::invalid_argument("K must not be empty");
  RequireFinite("K", s.K);
  const Eigen::Index m = s.K.rows();
  RequireShape("covariance Sigma", s.covariance, m, m);
  RequireFinite("covariance Sigma", s.covariance);
  RequireSymmetric("covariance Sigma", s.covariance);
  s.factor.compute(s.covariance);
  const Eigen::MatrixXd L = s.factor.matrixL();
  if (s.factor.info() != Eigen::Success || !(L.diagonal().minCoeff() > 0.0) || !L.allFinite()) {
    throw std::invalid_argument(
        "covariance Sigma must be positive definite (its Cholesky factor must exist), got " +
        FormatMatrix(s.covariance));
  }
  s.precision = s.factor.solve(Eigen::MatrixXd::Identity(m, m));
  RequireShape("gain Jacobian dvecK/dtheta (m*n rows, one column a parameter)", s.gain_jacobian,
               CheckedSize("the gain count m*n", m, s.K.cols()), s.gain_jacobian.cols());
  RequireFinite("gain Jacobian dvecK/dtheta", s.gain_jacobian);
  RequireLength("covariance derivatives dSigma/dtheta_p (one a parameter)",
                static_cast<Eigen::Index>(s.derivatives.size()), s.gain_jacobian.cols());
  for (std::size_t p = 0; p < s.derivatives.size(); ++p) {
    const std::string name = "dSigma/dtheta_" + std::to_string(p);
    RequireShape(name, s.derivatives[p], m, m);
    RequireFinite(name, s.derivatives[p]);
    RequireSymmetric(name, s.derivatives[p]);
    if (!s.derivatives[p].isZero(0.0)) {
      s.covariance_active.push_back(static_cast<Eigen::Index>(p));
      s.precision_traces.push_back(s.precision.cwiseProduct(s.derivatives[p]).sum());
    }
  }
  s.log_det = 2.0 * s.factor.matrixLLT().diagonal().array().log().sum();
  s.sparse_jacobian = s.gain_jacobian.sparseView();
  state_ = std::move(state);
}

ParameterisedGaussianPolicy ParameterisedGaussianPolicy::Restricted(
    const std::vector<Eigen::Index>& free) const {
  RequireFreeIndices(free, ParameterCount());
  Eigen::MatrixXd jacobian(state_->gain_jacobian.rows(), static_cast<Eigen::Index>(free.size()));
  std::vector<Eigen::MatrixXd> derivatives;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const Eigen::Index p = free[k];
    jacobian.col(static_cast<Eigen::Index>(k)) = state_->gain_jacobian.col(p);
    derivatives.push_back(state_->derivatives[static_cast<std::size_t>(p)]);
  }
  return {state_->K, state_->covariance, std::move(jacobian), std::move(derivatives)};
}

Eigen::VectorXd ParameterisedGaussianPolicy::Mean(const Eigen::VectorXd& x) const {
  RequireLength("x", x.size(), state_dim());
  return state_->K * x;
}

Eigen::VectorXd ParameterisedGaussianPolicy::Action(const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& epsilon) const {
  RequireLength("epsilon", epsilon.size(), action_dim());
  return Mean(x) + state_->factor.matrixL() * epsilon;
}

double ParameterisedGaussianPolicy::LogDensity(const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd z = state_->factor.matrixL().solve(u - Mean(x));  // L⁻¹e: eᵀΣ⁻¹e = |z|²
  return -0.5 * (z.squaredNorm() + state_->log_det +
                 static_cast<double>(action_dim()) * std::log(2.0 * std::numbers::pi));
}

Eigen::VectorXd ParameterisedGaussianPolicy::Score(const Eigen::VectorXd& x,
                                                   const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd a = state_->factor.solve(u - Mean(x));  // Σ⁻¹e
  Eigen::VectorXd vec_gain(state_->gain_jacobian.rows());       // vec(Σ⁻¹e xᵀ), row-major
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    vec_gain.segment(i * state_dim(), state_dim()) = a(i) * x;
  }
  Eigen::VectorXd score = state_->sparse_jacobian.transpose() * vec_gain;
  for (std::size_t k = 0; k < state_->covariance_active.size(); ++k) {
    const Eigen::Index p = state_->covariance_active[k];
    const Eigen::MatrixXd& S = state_->derivatives[static_cast<std::size_t>(p)];
    score(p) += 0.5 * (a.dot(S * a) - state_->precision_traces[k]);
  }
  return score;
}

Eigen::MatrixXd ParameterisedGaussianPolicy::StateMomentFisher(const Eigen::MatrixXd& M,
                                                               double count) const {
  RequireShape("state second moment M", M, state_dim(), state_dim());
  // Column q of (Σ⁻¹ ⊗ M)D is vec(Σ⁻¹ D_q M), D_q column q of D as an m×n matrix: a sum of
  // the outer products Σ⁻¹[:, i] M[j, :] of its nonzero entries (i, j). No Kronecker product
  // is formed: O(nnz(D)·m·n) flops and one column of memory besides F.
  const Eigen::Index n = state_dim(), d = ParameterCount();
  Eigen::MatrixXd F(d, d);
  Eigen::VectorXd column(state_->gain_jacobian.rows());
  for (Eigen::Index q = 0; q < d; ++q) {
    column.setZero();
    for (Eigen::SparseMatrix<double>::InnerIterator it(state_->sparse_jacobian, q); it; ++it) {
      const Eigen::Index i = it.row() / n, j = it.row() % n;
      for (Eigen::Index k = 0; k < action_dim(); ++k) {
        column.segment(k * n, n) += it.value() * state_->precision(k, i) * M.col(j);
      }
    }
    F.col(q) = state_->sparse_jacobian.transpose() * column;
  }
  std::vector<Eigen::MatrixXd> T;  // Σ⁻¹S_p of the active parameters
  for (Eigen::Index p : state_->covariance_active) {
    T.push_back(state_->precision * state_->derivatives[static_cast<std::size_t>(p)]);
  }
  for (std::size_t k = 0; k < T.size(); ++k) {
    for (std::size_t l = 0; l <= k; ++l) {
      const double entry = 0.5 * count * T[k].cwiseProduct(T[l].transpose()).sum();
      F(state_->covariance_active[k], state_->covariance_active[l]) += entry;
      if (l != k) F(state_->covariance_active[l], state_->covariance_active[k]) += entry;
    }
  }
  return 0.5 * (F + F.transpose());
}

Eigen::VectorXd ParameterisedGaussianPolicy::ChainGradient(const Eigen::MatrixXd& dJ_dK,
                                                           const Eigen::MatrixXd& dJ_dSigma) const {
  RequireShape("dJ/dK", dJ_dK, action_dim(), state_dim());
  RequireShape("dJ/dSigma", dJ_dSigma, action_dim(), action_dim());
  Eigen::VectorXd vec_gain(state_->gain_jacobian.rows());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    vec_gain.segment(i * state_dim(), state_dim()) = dJ_dK.row(i).transpose();
  }
  Eigen::VectorXd g = state_->sparse_jacobian.transpose() * vec_gain;
  for (Eigen::Index p : state_->covariance_active) {
    g(p) +=
        dJ_dSigma.cwiseProduct(state_->derivatives[static_cast<std::size_t>(p)].transpose()).sum();
  }
  return g;
}

}  // namespace natgrad
