#include "natgrad/learners/critic_covariance.h"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/QR>
#include <boost/random/uniform_int_distribution.hpp>

#include "natgrad/estimators/quadratic_features.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/rollout/gaussian_vector.h"

namespace natgrad {
namespace {

// The exact critic θ* = [v*; w*] at a frozen policy, and one transition's terms of its
// regression: φ̂_t, d_t = φ̂_t − γφ̃_t and the TD error δ_t = c_t − d_tᵀθ*.
class ExactCriticTerms {
 public:
  ExactCriticTerms(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy)
      : system_(system), policy_(policy) {
    const reference::DiscountedLqReference ref(system, policy);
    const Eigen::VectorXd v = QuadraticWeights(ref.P(), ref.value_constant());
    w_ = ref.CompatibleWeights();
    fisher_ = ref.Fisher();
    value_features_ = v.size();
    theta_.resize(v.size() + w_.size());
    theta_ << v, w_;
    phi_hat_.resize(theta_.size());
    difference_.resize(theta_.size());
  }

  void Set(const Transition& t) {
    phi_hat_ << QuadraticFeatures(t.x), policy_.Score(t.x, t.u);
    difference_ = phi_hat_;
    difference_.head(value_features_) -= system_.gamma() * QuadraticFeatures(t.x_next);
    td_ = t.cost - difference_.dot(theta_);
  }

  Eigen::Index size() const { return theta_.size(); }
  const Eigen::VectorXd& w() const { return w_; }
  const Eigen::MatrixXd& fisher() const { return fisher_; }
  const Eigen::VectorXd& phi_hat() const { return phi_hat_; }
  const Eigen::VectorXd& difference() const { return difference_; }
  double td() const { return td_; }

 private:
  const LinearQuadraticSystem& system_;
  const GaussianLinearPolicy& policy_;
  Eigen::VectorXd theta_, w_, phi_hat_, difference_;
  Eigen::MatrixXd fisher_;
  Eigen::Index value_features_ = 0;
  double td_ = 0.0;
};

// Σφ̂dᵀ, Σδ²φ̂φ̂ᵀ and Σδ² of a stream, turned into the sandwich's w block.
struct SandwichSums {
  explicit SandwichSums(Eigen::Index d)
      : A(Eigen::MatrixXd::Zero(d, d)), S(Eigen::MatrixXd::Zero(d, d)) {}

  void Add(const ExactCriticTerms& terms) {
    A.noalias() += terms.phi_hat() * terms.difference().transpose();
    S.noalias() += (terms.td() * terms.td()) * terms.phi_hat() * terms.phi_hat().transpose();
    squared_td += terms.td() * terms.td();
    ++count;
  }

  CriticCovariance Covariance(const ExactCriticTerms& terms) const {
    const double n = static_cast<double>(count);
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A / n);
    if (qr.rank() < A.rows()) {
      throw std::invalid_argument(
          "the critic covariance: the mean of phi_hat d^T is singular after " +
          std::to_string(count) + " transitions");
    }
    const Eigen::MatrixXd A_inverse = qr.inverse();
    const Eigen::MatrixXd sandwich = A_inverse * (S / n) * A_inverse.transpose();
    const Eigen::Index p = terms.w().size();
    const Eigen::MatrixXd w_block = sandwich.bottomRightCorner(p, p);
    return {.exact_w = terms.w(),
            .fisher = terms.fisher(),
            .w_covariance = 0.5 * (w_block + w_block.transpose()),
            .td_error_sd = std::sqrt(squared_td / n)};
  }

  Eigen::MatrixXd A, S;
  double squared_td = 0.0;
  long long count = 0;
};

double MedianMetricAngle(int draws, const Eigen::VectorXd& exact_w, const Eigen::MatrixXd& fisher,
                         const std::function<Eigen::VectorXd()>& draw) {
  if (draws < 1) {
    throw std::invalid_argument("a predicted angle needs draws >= 1, got " + std::to_string(draws));
  }
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(draws));
  for (int k = 0; k < draws; ++k) angles.push_back(MetricAngle(draw(), exact_w, fisher));
  return Quartiles(angles)[1];
}

}  // namespace

CriticCovariance EstimateCriticCovariance(const LinearQuadraticSystem& system,
                                          const GaussianLinearPolicy& policy,
                                          TransitionStream::Region inside, long long transitions,
                                          RandomSeed seed) {
  if (transitions < 1) {
    throw std::invalid_argument("the critic covariance needs >= 1 transition, got " +
                                std::to_string(transitions));
  }
  ExactCriticTerms terms(system, policy);
  SandwichSums sums(terms.size());
  TransitionStream stream(system, std::move(inside), seed);
  for (long long t = 0; t < transitions; ++t) {
    terms.Set(stream.Next(policy));
    sums.Add(terms);
  }
  return sums.Covariance(terms);
}

double PredictedMedianAngle(const CriticCovariance& c, long long n, int draws, RandomSeed seed) {
  if (n < 1) {
    throw std::invalid_argument("a predicted angle needs n >= 1, got " + std::to_string(n));
  }
  const GaussianVector estimate(c.exact_w, c.w_covariance / static_cast<double>(n));
  RandomEngine engine = seed.Engine();
  return MedianMetricAngle(draws, c.exact_w, c.fisher, [&] { return estimate.Draw(engine); });
}

void CriticResamplingOptions::Validate() const {
  RequireOptionAtLeast("starts", starts, 1);
  RequireOptionAtLeast("start_length", start_length, 1);
  RequireOptionAtLeast("block_length", block_length, 1);
  RequireOptionAtLeast("stream_length", stream_length, block_length);
}

CriticResampler::CriticResampler(const LinearQuadraticSystem& system,
                                 const GaussianLinearPolicy& policy,
                                 TransitionStream::Region inside, CriticResamplingOptions options,
                                 RandomSeed seed)
    : options_(options) {
  options.Validate();
  ExactCriticTerms terms(system, policy);
  const Eigen::Index d = terms.size();
  const auto piece = [&](TransitionStream& stream, long long length, Sums& sums,
                         SandwichSums* sandwich) {
    sums = {Eigen::MatrixXd::Zero(d, d), Eigen::VectorXd::Zero(d)};
    for (long long t = 0; t < length; ++t) {
      terms.Set(stream.Next(policy));
      sums.A.noalias() += terms.phi_hat() * terms.difference().transpose();
      sums.g += terms.td() * terms.phi_hat();
      if (sandwich) sandwich->Add(terms);
    }
  };
  starts_.resize(static_cast<std::size_t>(options.starts));
  for (int i = 0; i < options.starts; ++i) {
    TransitionStream stream(system, inside, seed.Substream(static_cast<std::uint64_t>(i)));
    piece(stream, options.start_length, starts_[i], nullptr);
  }
  SandwichSums sandwich(d);
  TransitionStream stream(system, std::move(inside),
                          seed.Substream(static_cast<std::uint64_t>(options.starts)));
  blocks_.resize(static_cast<std::size_t>(options.stream_length / options.block_length));
  for (Sums& block : blocks_) piece(stream, options.block_length, block, &sandwich);
  covariance_ = sandwich.Covariance(terms);
}

Eigen::VectorXd CriticResampler::DrawW(long long n, RandomEngine& engine) const {
  if (n < options_.start_length) {
    throw std::invalid_argument("a resampled critic needs n >= the start length " +
                                std::to_string(options_.start_length) + ", got " +
                                std::to_string(n));
  }
  const long long blocks = std::llround(static_cast<double>(n - options_.start_length) /
                                        static_cast<double>(options_.block_length));
  boost::random::uniform_int_distribution<std::size_t> start(0, starts_.size() - 1),
      block(0, blocks_.size() - 1);
  Sums sum = starts_[start(engine)];
  for (long long k = 0; k < blocks; ++k) {
    const Sums& b = blocks_[block(engine)];
    sum.A += b.A;
    sum.g += b.g;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(sum.A);
  const Eigen::Index p = covariance_.exact_w.size();
  if (qr.rank() < sum.A.rows()) return Eigen::VectorXd::Zero(p);
  return covariance_.exact_w + qr.solve(sum.g).tail(p);
}

double ResampledMedianAngle(const CriticResampler& resampler, long long n, int draws,
                            RandomSeed seed) {
  RandomEngine engine = seed.Engine();
  const CriticCovariance& c = resampler.covariance();
  return MedianMetricAngle(draws, c.exact_w, c.fisher, [&] { return resampler.DrawW(n, engine); });
}

}  // namespace natgrad
