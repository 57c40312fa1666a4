#include "natgrad/model/parameterised_gaussian_policy.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <unsupported/Eigen/KroneckerProduct>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

ParameterisedGaussianPolicy::ParameterisedGaussianPolicy(
    Eigen::MatrixXd K, Eigen::MatrixXd covariance, Eigen::MatrixXd gain_jacobian,
    std::vector<Eigen::MatrixXd> covariance_derivatives)
    : K_(std::move(K)),
      covariance_(std::move(covariance)),
      gain_jacobian_(std::move(gain_jacobian)),
      derivatives_(std::move(covariance_derivatives)) {
  if (K_.size() == 0) throw std::invalid_argument("K must not be empty");
  RequireFinite("K", K_);
  const Eigen::Index m = K_.rows();
  RequireShape("covariance Sigma", covariance_, m, m);
  RequireFinite("covariance Sigma", covariance_);
  RequireSymmetric("covariance Sigma", covariance_);
  factor_.compute(covariance_);
  const Eigen::MatrixXd L = factor_.matrixL();
  if (factor_.info() != Eigen::Success || !(L.diagonal().minCoeff() > 0.0) || !L.allFinite()) {
    throw std::invalid_argument(
        "covariance Sigma must be positive definite (its Cholesky factor must exist), got " +
        FormatMatrix(covariance_));
  }
  precision_ = factor_.solve(Eigen::MatrixXd::Identity(m, m));
  RequireShape("gain Jacobian dvecK/dtheta (m*n rows, one column a parameter)", gain_jacobian_,
               CheckedSize("the gain count m*n", m, K_.cols()), gain_jacobian_.cols());
  RequireFinite("gain Jacobian dvecK/dtheta", gain_jacobian_);
  RequireLength("covariance derivatives dSigma/dtheta_p (one a parameter)",
                static_cast<Eigen::Index>(derivatives_.size()), gain_jacobian_.cols());
  for (std::size_t p = 0; p < derivatives_.size(); ++p) {
    const std::string name = "dSigma/dtheta_" + std::to_string(p);
    RequireShape(name, derivatives_[p], m, m);
    RequireFinite(name, derivatives_[p]);
    RequireSymmetric(name, derivatives_[p]);
  }
}

ParameterisedGaussianPolicy ParameterisedGaussianPolicy::Restricted(
    const std::vector<Eigen::Index>& free) const {
  std::vector<bool> taken(static_cast<std::size_t>(ParameterCount()), false);
  Eigen::MatrixXd jacobian(gain_jacobian_.rows(), static_cast<Eigen::Index>(free.size()));
  std::vector<Eigen::MatrixXd> derivatives;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const Eigen::Index p = free[k];
    if (p < 0 || p >= ParameterCount() || taken[static_cast<std::size_t>(p)]) {
      throw std::invalid_argument(
          "free parameter index " + std::to_string(p) +
          (p < 0 || p >= ParameterCount()
               ? " must lie in [0, " + std::to_string(ParameterCount()) + ")"
               : " is given twice"));
    }
    taken[static_cast<std::size_t>(p)] = true;
    jacobian.col(static_cast<Eigen::Index>(k)) = gain_jacobian_.col(p);
    derivatives.push_back(derivatives_[static_cast<std::size_t>(p)]);
  }
  return {K_, covariance_, std::move(jacobian), std::move(derivatives)};
}

Eigen::VectorXd ParameterisedGaussianPolicy::Mean(const Eigen::VectorXd& x) const {
  RequireLength("x", x.size(), state_dim());
  return K_ * x;
}

Eigen::VectorXd ParameterisedGaussianPolicy::Action(const Eigen::VectorXd& x,
                                                    const Eigen::VectorXd& epsilon) const {
  RequireLength("epsilon", epsilon.size(), action_dim());
  return Mean(x) + factor_.matrixL() * epsilon;
}

double ParameterisedGaussianPolicy::LogDensity(const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd z = factor_.matrixL().solve(u - Mean(x));  // L⁻¹e: eᵀΣ⁻¹e = |z|²
  const double log_det = 2.0 * factor_.matrixLLT().diagonal().array().log().sum();
  return -0.5 * (z.squaredNorm() + log_det +
                 static_cast<double>(action_dim()) * std::log(2.0 * std::numbers::pi));
}

Eigen::VectorXd ParameterisedGaussianPolicy::Score(const Eigen::VectorXd& x,
                                                   const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd a = factor_.solve(u - Mean(x));  // Σ⁻¹e
  Eigen::VectorXd vec_gain(gain_jacobian_.rows());       // vec(Σ⁻¹e xᵀ), row-major
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    vec_gain.segment(i * state_dim(), state_dim()) = a(i) * x;
  }
  Eigen::VectorXd score = gain_jacobian_.transpose() * vec_gain;
  for (Eigen::Index p = 0; p < ParameterCount(); ++p) {
    const Eigen::MatrixXd& S = derivatives_[static_cast<std::size_t>(p)];
    score(p) += 0.5 * (a.dot(S * a) - precision_.cwiseProduct(S).sum());
  }
  return score;
}

Eigen::MatrixXd ParameterisedGaussianPolicy::StateMomentFisher(const Eigen::MatrixXd& M,
                                                               double count) const {
  RequireShape("state second moment M", M, state_dim(), state_dim());
  Eigen::MatrixXd F =
      gain_jacobian_.transpose() * Eigen::kroneckerProduct(precision_, M).eval() * gain_jacobian_;
  std::vector<Eigen::MatrixXd> T;  // Σ⁻¹S_p
  for (const Eigen::MatrixXd& S : derivatives_) T.push_back(precision_ * S);
  for (Eigen::Index p = 0; p < ParameterCount(); ++p) {
    for (Eigen::Index q = 0; q <= p; ++q) {
      const double entry = 0.5 * count *
                           T[static_cast<std::size_t>(p)]
                               .cwiseProduct(T[static_cast<std::size_t>(q)].transpose())
                               .sum();
      F(p, q) += entry;
      if (q != p) F(q, p) += entry;
    }
  }
  return 0.5 * (F + F.transpose());
}

Eigen::VectorXd ParameterisedGaussianPolicy::ChainGradient(const Eigen::MatrixXd& dJ_dK,
                                                           const Eigen::MatrixXd& dJ_dSigma) const {
  RequireShape("dJ/dK", dJ_dK, action_dim(), state_dim());
  RequireShape("dJ/dSigma", dJ_dSigma, action_dim(), action_dim());
  Eigen::VectorXd vec_gain(gain_jacobian_.rows());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    vec_gain.segment(i * state_dim(), state_dim()) = dJ_dK.row(i).transpose();
  }
  Eigen::VectorXd g = gain_jacobian_.transpose() * vec_gain;
  for (Eigen::Index p = 0; p < ParameterCount(); ++p) {
    g(p) += dJ_dSigma.cwiseProduct(derivatives_[static_cast<std::size_t>(p)].transpose()).sum();
  }
  return g;
}

}  // namespace natgrad
