#include "natgrad/verify/check_unbiased.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "natgrad/model/matrix_checks.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"

namespace natgrad::verify {
namespace {

void RequireOptions(const UnbiasedCheckOptions& o) {
  if (o.batches < 2 || o.episodes_per_batch < 1) {
    throw std::invalid_argument("unbiasedness check needs >= 2 batches of >= 1 episode, got " +
                                std::to_string(o.batches) + " of " +
                                std::to_string(o.episodes_per_batch));
  }
}

std::vector<Episode> Batch(const EpisodeSampler& sampler, const EpisodicLqProblem& p,
                           const UnbiasedCheckOptions& o, int batch) {
  std::vector<Episode> episodes;
  for (int e = 0; e < o.episodes_per_batch; ++e) {
    RandomEngine engine = RandomStream(o.seed, static_cast<std::uint64_t>(batch) *
                                                   o.episodes_per_batch + e);
    episodes.push_back(sampler.Sample(p.horizon, engine));
  }
  return episodes;
}

void RequireBatches(int batches) {
  if (batches < 2) {
    throw std::invalid_argument("a mean check needs >= 2 batches, got " +
                                std::to_string(batches));
  }
}

void RequireEstimate(const Eigen::VectorXd& estimate, Eigen::Index size, const std::string& what) {
  if (estimate.size() != size) {
    throw std::invalid_argument(what + " estimate must have " +
                                std::to_string(size) + " entries, got " +
                                std::to_string(estimate.size()));
  }
  for (Eigen::Index k = 0; k < size; ++k) {
    if (!std::isfinite(estimate(k))) {
      throw std::invalid_argument(what + " estimate: entry " + std::to_string(k) +
                                  " = " + FormatNumber(estimate(k)) + " is not finite");
    }
  }
}

// Row b: estimate_batch(b), b = 0 … batches − 1, each checked for size and finiteness.
Eigen::MatrixXd Collect(const BatchEstimate& estimate_batch, Eigen::Index size, int batches) {
  RequireBatches(batches);
  Eigen::MatrixXd estimates(batches, size);
  for (int b = 0; b < batches; ++b) {
    const Eigen::VectorXd g = estimate_batch(b);
    RequireEstimate(g, size, "batch " + std::to_string(b));
    estimates.row(b) = g.transpose();
  }
  return estimates;
}

Eigen::VectorXd UpperTriangle(const Eigen::MatrixXd& M) {
  Eigen::VectorXd v(M.rows() * (M.rows() + 1) / 2);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = i; j < M.cols(); ++j) v(k++) = M(i, j);
  }
  return v;
}

}  // namespace

MeanTestResult CheckMeanOfBatches(const BatchEstimate& estimate_batch,
                                  const Eigen::VectorXd& target, int batches,
                                  double false_failure_rate) {
  return HotellingT2Test(Collect(estimate_batch, target.size(), batches), target,
                         false_failure_rate);
}

MeanTestResult CheckMeanOfDependentBatches(const BatchEstimate& estimate_batch,
                                           const Eigen::VectorXd& target, int batches,
                                           double false_failure_rate) {
  const Eigen::MatrixXd estimates = Collect(estimate_batch, target.size(), batches);
  // Some entries are exact functions of others (a constant F_ηη, a gain block proportional
  // to another action's, a score confined to A − 1 directions, a structural zero): a
  // rank-revealing QR of the centred estimates picks a linearly independent set to test; every
  // other entry is an affine function of that set in every batch, and the target must obey the
  // same relation.
  const Eigen::RowVectorXd mean = estimates.colwise().mean();
  const Eigen::MatrixXd centred = estimates.rowwise() - mean;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(centred.rows(), centred.cols());
  qr.setThreshold(1e-9);  // pivots below 1e-9 of the largest count as dependence
  qr.compute(centred);
  const Eigen::Index rank = qr.rank();
  std::vector<Eigen::Index> independent;
  for (Eigen::Index k = 0; k < rank; ++k) independent.push_back(qr.colsPermutation().indices()(k));
  Eigen::MatrixXd tested(batches, rank), basis(batches, rank);
  Eigen::VectorXd tested_target(rank), tested_mean(rank);
  for (Eigen::Index k = 0; k < rank; ++k) {
    tested.col(k) = estimates.col(independent[k]);
    basis.col(k) = centred.col(independent[k]);
    tested_target(k) = target(independent[k]);
    tested_mean(k) = mean(independent[k]);
  }
  bool relations_hold = true;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> basis_qr(basis);
  for (Eigen::Index j = 0; j < target.size(); ++j) {
    const Eigen::VectorXd beta = basis_qr.solve(Eigen::VectorXd(centred.col(j)));
    const double predicted = mean(j) + beta.dot(tested_target - tested_mean);
    relations_hold = relations_hold && std::abs(predicted - target(j)) <=
                                           1e-8 * std::max(1.0, std::abs(target(j)));
  }
  MeanTestResult result = rank > 0 ? HotellingT2Test(tested, tested_target, false_failure_rate)
                                   : MeanTestResult{};
  if (!relations_hold) {
    result.rejected = true;
    result.p_value = 0.0;
    result.test += " (an entry fixed by the others differs from the target)";
  }
  return result;
}

MeanTestResult CheckUnbiased(const EpisodicGradientEstimator& estimator,
                             const EpisodicLqProblem& p, const UnbiasedCheckOptions& o) {
  return CheckEstimateMean(
      estimator, p, reference::FiniteHorizonLqReference(p.system, p.policy, p.horizon).Gradient(),
      o);
}

MeanTestResult CheckEstimateMean(const EpisodicGradientEstimator& estimator,
                                 const EpisodicLqProblem& p, const Eigen::VectorXd& target,
                                 const UnbiasedCheckOptions& o) {
  RequireOptions(o);
  const EpisodeSampler sampler(p.system, p.policy);
  MeanTestResult result = CheckMeanOfBatches(
      [&](int b) { return estimator(Batch(sampler, p, o, b), p.policy, p.system.gamma()); },
      target, o.batches, o.false_failure_rate);
  result.seed = o.seed;
  return result;
}

MeanTestResult CheckFisherUnbiased(const EpisodicFisherEstimator& estimator,
                                   const EpisodicLqProblem& p, const UnbiasedCheckOptions& o) {
  return CheckFisherMean(estimator, p,
                         reference::FiniteHorizonLqReference(p.system, p.policy, p.horizon).Fisher(),
                         o);
}

MeanTestResult CheckSymmetricMeanOfBatches(const BatchMatrixEstimate& estimate_batch,
                                           const Eigen::MatrixXd& target_matrix, int batches,
                                           double false_failure_rate) {
  const Eigen::Index d = target_matrix.rows();
  return CheckMeanOfDependentBatches(
      [&](int b) {
        const Eigen::MatrixXd F = estimate_batch(b);
        RequireEstimate(F.reshaped(), d * d, "matrix");
        return UpperTriangle(F);
      },
      UpperTriangle(target_matrix), batches, false_failure_rate);
}

MeanTestResult CheckFisherMean(const EpisodicFisherEstimator& estimator,
                               const EpisodicLqProblem& p, const Eigen::MatrixXd& target_matrix,
                               const UnbiasedCheckOptions& o) {
  RequireOptions(o);
  const Eigen::Index d = p.policy.ParameterCount();
  if (target_matrix.rows() != d || target_matrix.cols() != d) {
    throw std::invalid_argument("Fisher check: the target must be " + std::to_string(d) + "x" +
                                std::to_string(d));
  }
  const EpisodeSampler sampler(p.system, p.policy);
  MeanTestResult result = CheckSymmetricMeanOfBatches(
      [&](int b) {
        Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(d, d);
        for (const Episode& e : Batch(sampler, p, o, b)) sum += estimator(e, p.policy);
        return Eigen::MatrixXd(sum / o.episodes_per_batch);
      },
      target_matrix, o.batches, o.false_failure_rate);
  result.seed = o.seed;
  return result;
}

}  // namespace natgrad::verify
