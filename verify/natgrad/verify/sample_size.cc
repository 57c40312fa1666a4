#include "natgrad/verify/sample_size.h"

#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/non_central_f.hpp>

#include "natgrad/math/matrix_checks.h"

namespace natgrad::verify {

double BonferroniRate(double total, int assertions) {
  if (!(total > 0.0 && total < 1.0) || assertions < 1) {
    throw std::invalid_argument("Bonferroni: need a total rate in (0, 1) and >= 1 assertion, got " +
                                FormatNumber(total) + " over " + std::to_string(assertions));
  }
  return total / assertions;
}

double HotellingPower(Eigen::Index n, Eigen::Index d, double noncentrality, double alpha) {
  if (n <= d || d < 1) {
    throw std::invalid_argument("Hotelling power needs n > d >= 1, got n = " + std::to_string(n) +
                                ", d = " + std::to_string(d));
  }
  const double v1 = static_cast<double>(d), v2 = static_cast<double>(n - d);
  const double critical = boost::math::quantile(
      boost::math::complement(boost::math::fisher_f_distribution<double>(v1, v2), alpha));
  if (noncentrality <= 0.0) return alpha;
  return boost::math::cdf(boost::math::complement(
      boost::math::non_central_f_distribution<double>(v1, v2, noncentrality), critical));
}

Eigen::Index PlanHotellingSampleSize(const Eigen::MatrixXd& pilot_covariance,
                                     const Eigen::VectorXd& bias, double alpha, double power) {
  const Eigen::LLT<Eigen::MatrixXd> llt(pilot_covariance);
  if (llt.info() != Eigen::Success || pilot_covariance.rows() != bias.size()) {
    throw std::invalid_argument(
        "sample-size planning needs a positive definite pilot covariance "
        "of the bias's size");
  }
  const double per_sample = bias.dot(llt.solve(bias));  // δᵀΣ⁻¹δ
  if (!(per_sample > 0.0)) throw std::invalid_argument("sample-size planning needs a bias != 0");
  const Eigen::Index d = bias.size();
  const auto enough = [&](Eigen::Index n) {
    return HotellingPower(n, d, static_cast<double>(n) * per_sample, alpha) >= power;
  };
  Eigen::Index high = d + 2;
  while (!enough(high)) {
    if (high > 1'000'000'000) {
      throw std::invalid_argument("sample-size planning: no n <= 1e9 reaches power " +
                                  FormatNumber(power));
    }
    high *= 2;
  }
  Eigen::Index low = d + 1;  // not enough, or the smallest admissible n
  while (high - low > 1) {
    const Eigen::Index mid = low + (high - low) / 2;
    (enough(mid) ? high : low) = mid;
  }
  return high;
}

}  // namespace natgrad::verify
