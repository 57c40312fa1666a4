#include "natgrad/learners/critic_covariance.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/QR>

#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/rollout/gaussian_vector.h"

namespace natgrad {

CriticCovariance EstimateCriticCovariance(const LinearQuadraticSystem& system,
                                          const GaussianLinearPolicy& policy,
                                          TransitionStream::Region inside, long long transitions,
                                          RandomSeed seed) {
  if (transitions < 1) {
    throw std::invalid_argument("the critic covariance needs >= 1 transition, got " +
                                std::to_string(transitions));
  }
  const reference::DiscountedLqReference ref(system, policy);
  const Eigen::VectorXd v = QuadraticWeights(ref.P(), ref.value_constant());
  const Eigen::VectorXd w = ref.CompatibleWeights();
  Eigen::VectorXd exact(v.size() + w.size());
  exact << v, w;
  const Eigen::Index d = exact.size();
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(d, d), S = Eigen::MatrixXd::Zero(d, d);
  double squared_td = 0.0;
  TransitionStream stream(system, std::move(inside), seed);
  Eigen::VectorXd phi_hat(d), difference(d);
  for (long long t = 0; t < transitions; ++t) {
    const Transition tr = stream.Next(policy);
    phi_hat << QuadraticFeatures(tr.x), policy.Score(tr.x, tr.u);
    difference = phi_hat;
    difference.head(v.size()) -= system.gamma() * QuadraticFeatures(tr.x_next);
    const double td = tr.cost - difference.dot(exact);  // δ_t
    A.noalias() += phi_hat * difference.transpose();
    S.noalias() += (td * td) * phi_hat * phi_hat.transpose();
    squared_td += td * td;
  }
  const double n = static_cast<double>(transitions);
  A /= n;
  S /= n;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < d) {
    throw std::invalid_argument(
        "the critic covariance: the mean of phi_hat d^T is singular after " +
        std::to_string(transitions) + " transitions");
  }
  const Eigen::MatrixXd A_inverse = qr.inverse();
  const Eigen::MatrixXd sandwich = A_inverse * S * A_inverse.transpose();
  const Eigen::MatrixXd w_block = sandwich.bottomRightCorner(w.size(), w.size());
  return {.exact_w = w,
          .fisher = ref.Fisher(),
          .w_covariance = 0.5 * (w_block + w_block.transpose()),
          .td_error_sd = std::sqrt(squared_td / n)};
}

double PredictedMedianAngle(const CriticCovariance& c, long long n, int draws, RandomSeed seed) {
  if (n < 1 || draws < 1) {
    throw std::invalid_argument("a predicted angle needs n >= 1 and draws >= 1, got n = " +
                                std::to_string(n) + ", draws = " + std::to_string(draws));
  }
  const GaussianVector estimate(c.exact_w, c.w_covariance / static_cast<double>(n));
  RandomEngine engine = seed.Engine();
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(draws));
  for (int k = 0; k < draws; ++k) {
    angles.push_back(MetricAngle(estimate.Draw(engine), c.exact_w, c.fisher));
  }
  return Quartiles(std::move(angles))[1];
}

}  // namespace natgrad
