#include "natgrad/verify/mean_tests.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>

#include "natgrad/math/matrix_checks.h"

namespace natgrad::verify {
namespace {

void RequireRate(double alpha) {
  if (!(alpha > 0.0 && alpha < 1.0)) {
    throw std::invalid_argument("false-failure rate must lie in (0, 1), got " +
                                FormatNumber(alpha));
  }
}

void RequireSamples(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference) {
  if (samples.cols() != reference.size() || samples.rows() < 2 || !samples.allFinite()) {
    throw std::invalid_argument(
        "mean test: need >= 2 finite samples of dimension " + std::to_string(reference.size()) +
        ", got " + std::to_string(samples.rows()) + "x" + std::to_string(samples.cols()));
  }
}

MeanTestResult Start(const char* name, const Eigen::MatrixXd& samples,
                     const Eigen::VectorXd& reference, double alpha) {
  MeanTestResult r;
  r.test = name;
  r.n = samples.rows();
  r.dimension = samples.cols();
  r.false_failure_rate = alpha;
  r.mean = samples.colwise().mean().transpose();
  r.reference = reference;
  return r;
}

// n·(x̄ − μ)ᵀ M⁻¹ (x̄ − μ) for positive definite M, with its factorisation checked.
double Quadratic(const MeanTestResult& r, const Eigen::MatrixXd& M, const char* what) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument(std::string("mean test: the ") + what +
                                " is not positive definite (a component with zero variance?)");
  }
  const Eigen::VectorXd difference = r.mean - r.reference;
  return static_cast<double>(r.n) * difference.dot(llt.solve(difference));
}

}  // namespace

std::string MeanTestResult::Describe() const {
  std::ostringstream out;
  out.precision(6);
  out << test << " test of the mean, seed " << seed << ", n = " << n << ", d = " << dimension
      << ": statistic " << statistic << ", threshold " << threshold << ", p-value " << p_value
      << ", false-failure rate " << false_failure_rate << (rejected ? " -> REJECTED" : " -> ok")
      << "\n  mean      " << mean.transpose() << "\n  reference " << reference.transpose()
      << "\n  detectable bias " << detectable_bias.transpose();
  return out.str();
}

MeanTestResult HotellingT2Test(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference,
                               double alpha) {
  RequireRate(alpha);
  RequireSamples(samples, reference);
  MeanTestResult r = Start("Hotelling T2", samples, reference, alpha);
  const double n = static_cast<double>(r.n), d = static_cast<double>(r.dimension);
  if (r.n <= r.dimension) {
    throw std::invalid_argument("Hotelling T2 needs n > d, got n = " + std::to_string(r.n) +
                                ", d = " + std::to_string(r.dimension));
  }
  const Eigen::MatrixXd centred = samples.rowwise() - r.mean.transpose();
  const Eigen::MatrixXd S = centred.transpose() * centred / (n - 1.0);
  r.statistic = Quadratic(r, S, "sample covariance");
  const boost::math::fisher_f_distribution<double> f(d, n - d);
  const double scale = d * (n - 1.0) / (n - d);  // T² = scale·F
  r.p_value = HotellingPValue(r.statistic, n, d);
  r.threshold = scale * boost::math::quantile(boost::math::complement(f, alpha));
  r.rejected = r.statistic > r.threshold;
  r.detectable_bias = (r.threshold * S.diagonal() / n).cwiseSqrt();
  return r;
}

double HotellingPValue(double t2, double n, double d) {
  const boost::math::fisher_f_distribution<double> f(d, n - d);
  return std::max(kLeastPValue,
                  boost::math::cdf(boost::math::complement(f, t2 * (n - d) / (d * (n - 1.0)))));
}

MeanTestResult ChiSquareMeanTest(const Eigen::MatrixXd& samples, const Eigen::VectorXd& reference,
                                 const Eigen::MatrixXd& covariance, double alpha) {
  RequireRate(alpha);
  RequireSamples(samples, reference);
  RequireShape("covariance", covariance, reference.size(), reference.size());
  MeanTestResult r = Start("chi-square", samples, reference, alpha);
  r.statistic = Quadratic(r, covariance, "covariance");
  const boost::math::chi_squared_distribution<double> chi2(static_cast<double>(r.dimension));
  r.p_value = std::max(kLeastPValue, boost::math::cdf(boost::math::complement(chi2, r.statistic)));
  r.threshold = boost::math::quantile(boost::math::complement(chi2, alpha));
  r.rejected = r.statistic > r.threshold;
  r.detectable_bias = (r.threshold * covariance.diagonal() / static_cast<double>(r.n)).cwiseSqrt();
  return r;
}

void RequireEstimate(const Eigen::VectorXd& estimate, Eigen::Index size, const std::string& context,
                     const std::vector<std::string>& labels) {
  if (estimate.size() != size) {
    throw std::invalid_argument(context + ": the estimate has " + std::to_string(estimate.size()) +
                                " entries, the target " + std::to_string(size));
  }
  for (Eigen::Index k = 0; k < size; ++k) {
    if (!std::isfinite(estimate(k))) {
      std::string label;
      if (labels.empty()) {
        label = '[';
        label += std::to_string(k);
        label += ']';
      } else {
        label = labels[static_cast<std::size_t>(k)];
      }
      throw std::invalid_argument(context + ": entry " + label + " = " + FormatNumber(estimate(k)) +
                                  " is not finite");
    }
  }
}

}  // namespace natgrad::verify
