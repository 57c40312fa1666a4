#include "natgrad/verify/confidence_sequence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/verify/mean_tests.h"

namespace natgrad::verify {
namespace {

// u(x) = (1 + 1/x)(2 log(1/q) + r log(1 + x)) at x = nρ².
double MixtureThreshold(double x, double log_inverse_rate, double r) {
  return (1.0 + 1.0 / x) * (2.0 * log_inverse_rate + r * std::log1p(x));
}

// The x = nρ² at which u(x) is least: u is convex in log x; golden-section search on
// log x ∈ [−10, 30] (the least lies near x ≈ 2 log(1/q)/r + 1, inside for every q and r).
double LeastMixtureX(double log_inverse_rate, double r) {
  const auto u = [&](double log_x) {
    return MixtureThreshold(std::exp(log_x), log_inverse_rate, r);
  };
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  double low = -10.0, high = 30.0;
  for (int i = 0; i < 100; ++i) {
    const double a = high - golden * (high - low), b = low + golden * (high - low);
    (u(a) < u(b) ? high : low) = u(a) < u(b) ? b : a;
  }
  return std::exp(0.5 * (low + high));
}

}  // namespace

MixtureBoundary::MixtureBoundary(double rate, Eigen::Index dimension, double planned)
    : rate_(rate), dimension_(static_cast<double>(dimension)) {
  if (!(rate > 0.0 && rate < 1.0) || dimension < 1 || !(planned >= 1.0)) {
    throw std::invalid_argument(
        "mixture boundary: need a rate in (0, 1), dimension >= 1 and a "
        "planned size >= 1, got " +
        FormatNumber(rate) + ", " + std::to_string(dimension) + ", " + FormatNumber(planned));
  }
  rho2_ = LeastMixtureX(-std::log(rate_), dimension_) / planned;
}

double MixtureBoundary::SmallSampleFactor(long long n) const {
  const double nn = static_cast<double>(n);
  if (!(nn > dimension_ + 1.0)) {
    throw std::invalid_argument("mixture boundary: need more than " +
                                std::to_string(static_cast<long long>(dimension_) + 1) +
                                " samples, got " + std::to_string(n));
  }
  const boost::math::fisher_f_distribution<double> f(dimension_, nn - dimension_);
  const double hotelling = dimension_ * (nn - 1.0) / (nn - dimension_) *
                           boost::math::quantile(boost::math::complement(f, rate_));
  const boost::math::chi_squared_distribution<double> chi2(dimension_);
  return hotelling / boost::math::quantile(boost::math::complement(chi2, rate_));
}

double MixtureBoundary::Threshold(long long n) const {
  return MixtureThreshold(static_cast<double>(n) * rho2_, -std::log(rate_), dimension_) *
         SmallSampleFactor(n);
}

double MixtureBoundary::SmallestThreshold() const {
  return MixtureThreshold(LeastMixtureX(-std::log(rate_), dimension_), -std::log(rate_),
                          dimension_);
}

double MixtureBoundary::PValue(double t2, long long n) const {
  // Solve t2/κ_n = u_n(q) for q: p < rate exactly when t2 > Threshold(n).
  const double x = static_cast<double>(n) * rho2_;
  const double log_inverse =
      0.5 * (t2 / SmallSampleFactor(n) / (1.0 + 1.0 / x) - dimension_ * std::log1p(x));
  return std::clamp(std::exp(-log_inverse), kLeastPValue, 1.0);
}

RunningMoments::RunningMoments(Eigen::Index dimension)
    : mean_(Eigen::VectorXd::Zero(dimension)),
      scatter_(Eigen::MatrixXd::Zero(dimension, dimension)),
      power_sums_(Eigen::MatrixXd::Zero(dimension, 4)) {}

void RunningMoments::Add(const Eigen::MatrixXd& rows) {
  if (rows.rows() == 0) return;
  const double m = static_cast<double>(rows.rows());
  const Eigen::VectorXd block_mean = rows.colwise().mean().transpose();
  if (count_ == 0) shift_ = block_mean;
  const Eigen::ArrayXXd shifted = (rows.rowwise() - shift_.transpose()).array();
  Eigen::ArrayXXd power = shifted;
  for (int p = 0; p < 4; ++p, power *= shifted) {
    power_sums_.col(p) += power.colwise().sum().transpose().matrix();
  }
  const Eigen::MatrixXd centred = rows.rowwise() - block_mean.transpose();
  const double n = static_cast<double>(count_);
  const Eigen::VectorXd shift = block_mean - mean_;
  scatter_ += centred.transpose() * centred + (n * m / (n + m)) * shift * shift.transpose();
  mean_ += (m / (n + m)) * shift;
  count_ += rows.rows();
}

Eigen::MatrixXd RunningMoments::Covariance() const {
  return scatter_ / static_cast<double>(count_ - 1);
}

Eigen::VectorXd RunningMoments::Kurtosis() const {
  const double n = static_cast<double>(count_);
  const Eigen::ArrayXd d = power_sums_.col(0).array() / n;  // x̄ − c
  const Eigen::ArrayXd s2 = power_sums_.col(1).array() / n, s3 = power_sums_.col(2).array() / n,
                       s4 = power_sums_.col(3).array() / n;
  const Eigen::ArrayXd m2 = s2 - d * d;
  const Eigen::ArrayXd m4 = s4 - 4.0 * d * s3 + 6.0 * d * d * s2 - 3.0 * d.pow(4);
  return (m4 / (m2 * m2)).matrix();
}

}  // namespace natgrad::verify
