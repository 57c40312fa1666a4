#include "natgrad/model/gaussian_linear_policy.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

// s(η) = 1/(1 + exp(η)) and 1 − s(η) = s(−η), each without overflow.
double Logistic(double eta) {
  if (eta >= 0.0) {
    const double e = std::exp(-eta);
    return e / (1.0 + e);
  }
  return 1.0 / (1.0 + std::exp(eta));
}

}  // namespace

GaussianLinearPolicy::GaussianLinearPolicy(Eigen::MatrixXd K, Eigen::VectorXd eta, double sigma_min)
    : K_(std::move(K)), eta_(std::move(eta)), sigma_min_(sigma_min) {
  if (K_.size() == 0) throw std::invalid_argument("K must not be empty");
  RequireFinite("K", K_);
  RequireFinite("eta", eta_);
  RequireLength("eta", eta_.size(), K_.rows());
  RequirePositive("sigma_min", sigma_min_);
  sigma_ = eta_.unaryExpr([&](double e) { return sigma_min_ + Logistic(e); });
  sigma_derivative_ = eta_.unaryExpr([](double e) { return -Logistic(e) * Logistic(-e); });
}

GaussianLinearPolicy GaussianLinearPolicy::FromTheta(const Eigen::VectorXd& theta,
                                                     Eigen::Index state_dim,
                                                     Eigen::Index action_dim, double sigma_min) {
  RequireCount("state_dim n", state_dim);
  RequireCount("action_dim m", action_dim);
  RequireLength("theta (m·n gains then m log-scale parameters η)", theta.size(),
                CheckedSize("the parameter count m·n + m", action_dim, state_dim, action_dim));
  Eigen::MatrixXd K(action_dim, state_dim);
  for (Eigen::Index i = 0; i < action_dim; ++i) {
    for (Eigen::Index j = 0; j < state_dim; ++j) K(i, j) = theta(GainIndex(i, j, state_dim));
  }
  return GaussianLinearPolicy(std::move(K), theta.tail(action_dim), sigma_min);
}

Eigen::VectorXd GaussianLinearPolicy::Theta() const {
  Eigen::VectorXd theta(ParameterCount());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    theta.segment(GainIndex(i, 0, state_dim()), state_dim()) = K_.row(i).transpose();
  }
  theta.tail(action_dim()) = eta_;
  return theta;
}

Eigen::VectorXd GaussianLinearPolicy::SigmaSecondDerivative() const {
  return eta_.unaryExpr([](double e) {
    const double s = Logistic(e);
    return s * Logistic(-e) * (Logistic(-e) - s);
  });
}

Eigen::VectorXd GaussianLinearPolicy::Mean(const Eigen::VectorXd& x) const {
  RequireLength("x", x.size(), state_dim());
  return K_ * x;
}

Eigen::VectorXd GaussianLinearPolicy::Action(const Eigen::VectorXd& x,
                                             const Eigen::VectorXd& epsilon) const {
  RequireLength("epsilon", epsilon.size(), action_dim());
  return Mean(x) + Sigma().cwiseProduct(epsilon);
}

double GaussianLinearPolicy::LogDensity(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd& sigma = Sigma();
  const Eigen::VectorXd z = (u - Mean(x)).cwiseQuotient(sigma);
  return -0.5 * z.squaredNorm() - sigma.array().log().sum() -
         0.5 * static_cast<double>(action_dim()) * std::log(2.0 * std::numbers::pi);
}

Eigen::VectorXd GaussianLinearPolicy::Score(const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::VectorXd& sigma = sigma_;
  const Eigen::VectorXd& dsigma = sigma_derivative_;
  const Eigen::VectorXd e = u - Mean(x);
  Eigen::VectorXd score(ParameterCount());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    const double s2 = sigma(i) * sigma(i);
    score.segment(GainIndex(i, 0, state_dim()), state_dim()) = (e(i) / s2) * x;
    score(EtaIndex(i)) = (e(i) * e(i) / (s2 * sigma(i)) - 1.0 / sigma(i)) * dsigma(i);
  }
  return score;
}

Eigen::MatrixXd GaussianLinearPolicy::ScoreHessian(const Eigen::VectorXd& x,
                                                   const Eigen::VectorXd& u) const {
  RequireLength("u", u.size(), action_dim());
  const Eigen::Index n = state_dim();
  const Eigen::VectorXd& sigma = Sigma();
  const Eigen::VectorXd& d1 = SigmaDerivative();
  const Eigen::VectorXd d2 = SigmaSecondDerivative();
  const Eigen::VectorXd e = u - Mean(x);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(ParameterCount(), ParameterCount());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    const double s = sigma(i), e2 = e(i) * e(i);
    const Eigen::Index k = GainIndex(i, 0, n), h = EtaIndex(i);
    H.block(k, k, n, n) = -(x * x.transpose()) / (s * s);
    // ∂²/∂K_ij∂η_i = −2 e_i x_j σ_i'/σ_i³.
    H.block(k, h, n, 1) = (-2.0 * e(i) * d1(i) / (s * s * s)) * x;
    H.block(h, k, 1, n) = H.block(k, h, n, 1).transpose();
    // ∂²/∂η_i² = (1/σ² − 3e²/σ⁴)·σ'² + (e²/σ³ − 1/σ)·σ''.
    H(h, h) = (1.0 / (s * s) - 3.0 * e2 / (s * s * s * s)) * d1(i) * d1(i) +
              (e2 / (s * s * s) - 1.0 / s) * d2(i);
  }
  return H;
}

Eigen::MatrixXd GaussianLinearPolicy::PointFisher(const Eigen::VectorXd& x) const {
  RequireLength("x", x.size(), state_dim());
  return StateMomentFisher(x * x.transpose(), 1.0);
}

Eigen::MatrixXd GaussianLinearPolicy::StateMomentFisher(const Eigen::MatrixXd& M,
                                                        double count) const {
  const Eigen::Index n = state_dim();
  RequireShape("state moment", M, n, n);
  const Eigen::VectorXd& sigma = Sigma();
  const Eigen::VectorXd& d1 = SigmaDerivative();
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(ParameterCount(), ParameterCount());
  for (Eigen::Index i = 0; i < action_dim(); ++i) {
    const Eigen::Index k = GainIndex(i, 0, n);
    F.block(k, k, n, n) = M / (sigma(i) * sigma(i));
    const double ratio = d1(i) / sigma(i);
    F(EtaIndex(i), EtaIndex(i)) = count * 2.0 * ratio * ratio;
  }
  return F;
}

}  // namespace natgrad
