#include "natgrad/model/gaussian_parameterisation.h"

#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {
namespace {

constexpr std::array<std::pair<CovarianceParameters, const char*>, 6> kNames{{
    {CovarianceParameters::kFixed, "fixed"},
    {CovarianceParameters::kStd, "std"},
    {CovarianceParameters::kLogStd, "log_std"},
    {CovarianceParameters::kSoftplusStd, "softplus_std"},
    {CovarianceParameters::kLogisticStd, "logistic_std"},
    {CovarianceParameters::kCholesky, "cholesky"},
}};

// σ_i and dσ_i/dρ_i of a diagonal map, from ρ = θ's covariance part.
struct StandardDeviations {
  Eigen::VectorXd sigma, derivative;
};

StandardDeviations DiagonalMap(const GaussianParameterisation& p, const Eigen::VectorXd& rho) {
  StandardDeviations s{rho, Eigen::VectorXd::Ones(rho.size())};
  switch (p.covariance) {
    case CovarianceParameters::kStd: break;
    case CovarianceParameters::kLogStd:
      s.sigma = rho.array().exp();
      s.derivative = s.sigma;
      break;
    case CovarianceParameters::kSoftplusStd:  // log(1 + e^ρ) and its slope 1/(1 + e^−ρ)
      s.sigma = rho.unaryExpr([](double r) {
        return r > 0.0 ? r + std::log1p(std::exp(-r)) : std::log1p(std::exp(r));
      });
      s.derivative = rho.unaryExpr([](double r) { return 1.0 / (1.0 + std::exp(-r)); });
      break;
    default: {  // kLogisticStd: the paper's map, as natgrad's own policy computes it
      const GaussianLinearPolicy paper(Eigen::MatrixXd::Zero(rho.size(), 1), rho, p.sigma_min);
      s.sigma = paper.Sigma();
      s.derivative = paper.SigmaDerivative();
    }
  }
  return s;
}

}  // namespace

std::string CovarianceParametersName(CovarianceParameters kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  throw std::invalid_argument("unknown covariance parameterisation");
}

CovarianceParameters ParseCovarianceParameters(const std::string& name) {
  std::string known;
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
    known += (known.empty() ? "" : ", ") + std::string(n);
  }
  throw std::invalid_argument("covariance parameterisation must be one of " + known + ", got '" +
                              name + "'");
}

Eigen::Index GaussianParameterisation::ParameterCount() const {
  RequireCount("state_dim n", state_dim);
  RequireCount("action_dim m", action_dim);
  const Eigen::Index gains = CheckedSize("the gain count m*n", action_dim, state_dim);
  switch (covariance) {
    case CovarianceParameters::kFixed: return gains;
    case CovarianceParameters::kCholesky:  // m(m+1)/2 as a product of integers
      return action_dim % 2 == 0 ? CheckedSize("the parameter count m*n + m(m+1)/2", action_dim / 2,
                                               action_dim + 1, gains)
                                 : CheckedSize("the parameter count m*n + m(m+1)/2", action_dim,
                                               (action_dim + 1) / 2, gains);
    default: return CheckedSize("the parameter count m*n + m", 1, action_dim, gains);
  }
}

ParameterisedGaussianPolicy GaussianParameterisation::At(const Eigen::VectorXd& theta) const {
  const Eigen::Index d = ParameterCount(), n = state_dim, m = action_dim, gains = m * n;
  RequireLength("theta", theta.size(), d);
  RequireFinite("theta", theta);
  Eigen::MatrixXd K(m, n);
  for (Eigen::Index i = 0; i < m; ++i) K.row(i) = theta.segment(i * n, n).transpose();
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(gains, d);
  jacobian.leftCols(gains).setIdentity();
  std::vector<Eigen::MatrixXd> derivatives(static_cast<std::size_t>(gains),
                                           Eigen::MatrixXd::Zero(m, m));
  Eigen::MatrixXd Sigma;
  const Eigen::VectorXd rest = theta.tail(d - gains);
  if (covariance == CovarianceParameters::kFixed) {
    Sigma = fixed_covariance;
  } else if (covariance == CovarianceParameters::kCholesky) {
    // Σ = LLᵀ: ∂Σ/∂L_ij = E_ij Lᵀ + L E_ji.
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(m, m);
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) L(i, j) = rest(k++);
    }
    Sigma = L * L.transpose();
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) {
        Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m, m);
        E(i, j) = 1.0;
        derivatives.push_back(E * L.transpose() + L * E.transpose());
      }
    }
  } else {
    if (covariance == CovarianceParameters::kLogisticStd) RequirePositive("sigma_min", sigma_min);
    const StandardDeviations s = DiagonalMap(*this, rest);
    Sigma = s.sigma.cwiseAbs2().asDiagonal();
    for (Eigen::Index i = 0; i < m; ++i) {  // ∂σ_i²/∂ρ_i = 2σ_iσ_i'
      Eigen::MatrixXd S = Eigen::MatrixXd::Zero(m, m);
      S(i, i) = 2.0 * s.sigma(i) * s.derivative(i);
      derivatives.push_back(std::move(S));
    }
  }
  return {std::move(K), std::move(Sigma), std::move(jacobian), std::move(derivatives)};
}

ParameterisedGaussianPolicy Parameterised(const GaussianLinearPolicy& policy) {
  return GaussianParameterisation{policy.state_dim(),
                                  policy.action_dim(),
                                  CovarianceParameters::kLogisticStd,
                                  {},
                                  policy.sigma_min()}
      .At(policy.Theta());
}

}  // namespace natgrad
