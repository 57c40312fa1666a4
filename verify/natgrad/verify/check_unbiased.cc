#include "natgrad/verify/check_unbiased.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/dependent_entries.h"
#include "natgrad/verify/matrix_entries.h"

namespace natgrad::verify {

void UnbiasedCheckOptions::Validate() const {
  RequireOptionAtLeast("batches", batches, 2);
  RequireOptionAtLeast("episodes_per_batch", episodes_per_batch, 1);
  RequireOptionIn("false_failure_rate", false_failure_rate, 0.0, 1.0, Bounds::kOpen);
}

namespace {

std::vector<Episode> Batch(const EpisodeSampler& sampler, const EpisodicLqProblem& p,
                           const UnbiasedCheckOptions& o, int batch) {
  std::vector<Episode> episodes;
  for (int e = 0; e < o.episodes_per_batch; ++e) {
    RandomEngine engine =
        RandomStream(o.seed, static_cast<std::uint64_t>(batch) * o.episodes_per_batch + e);
    episodes.push_back(sampler.Sample(p.horizon, engine));
  }
  return episodes;
}

void RequireBatches(int batches) {
  if (batches < 2) {
    throw std::invalid_argument("a mean check needs >= 2 batches, got " + std::to_string(batches));
  }
}

// Row b: estimate_batch(b), b = 0 … batches − 1, each checked for size and finiteness.
Eigen::MatrixXd Collect(const BatchEstimate& estimate_batch, Eigen::Index size, int batches) {
  RequireBatches(batches);
  Eigen::MatrixXd estimates(batches, size);
  for (int b = 0; b < batches; ++b) {
    const Eigen::VectorXd g = estimate_batch(b);
    RequireEstimate(g, size, "batch " + std::to_string(b), {});
    estimates.row(b) = g.transpose();
  }
  return estimates;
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
  const EntryDependence dependence = FindEntryDependence(estimates);
  const bool relations_hold = dependence.FirstBrokenRelation(target) < 0;
  const auto rank = static_cast<Eigen::Index>(dependence.independent.size());
  MeanTestResult result =
      rank > 0 ? HotellingT2Test(SelectColumns(estimates, dependence.independent),
                                 SelectEntries(target, dependence.independent), false_failure_rate)
               : MeanTestResult{};
  if (!relations_hold) {
    result.rejected = true;
    result.p_value = kLeastPValue;  // no mean with the relation of every batch is the target
    result.test += " (an entry fixed by the others differs from the target)";
  }
  return result;
}

MeanTestResult CheckUnbiased(const EpisodicGradientEstimator& estimator, const EpisodicLqProblem& p,
                             const UnbiasedCheckOptions& o) {
  return CheckEstimateMean(
      estimator, p, reference::FiniteHorizonLqReference(p.system, p.policy, p.horizon).Gradient(),
      o);
}

MeanTestResult CheckEstimateMean(const EpisodicGradientEstimator& estimator,
                                 const EpisodicLqProblem& p, const Eigen::VectorXd& target,
                                 const UnbiasedCheckOptions& o) {
  o.Validate();
  const EpisodeSampler sampler(p.system, p.policy);
  MeanTestResult result = CheckMeanOfBatches(
      [&](int b) { return estimator(Batch(sampler, p, o, b), p.policy, p.system.gamma()); }, target,
      o.batches, o.false_failure_rate);
  result.seed = o.seed;
  return result;
}

MeanTestResult CheckFisherUnbiased(const EpisodicFisherEstimator& estimator,
                                   const EpisodicLqProblem& p, const UnbiasedCheckOptions& o) {
  return CheckFisherMean(
      estimator, p, reference::FiniteHorizonLqReference(p.system, p.policy, p.horizon).Fisher(), o);
}

MeanTestResult CheckSymmetricMeanOfBatches(const BatchMatrixEstimate& estimate_batch,
                                           const Eigen::MatrixXd& target_matrix, int batches,
                                           double false_failure_rate) {
  const Eigen::Index d = target_matrix.rows();
  return CheckMeanOfDependentBatches(
      [&](int b) {
        const Eigen::MatrixXd F = estimate_batch(b);
        RequireEstimate(F.reshaped(), d * d, "batch " + std::to_string(b) + " (matrix)", {});
        return UpperTriangle(F);
      },
      UpperTriangle(target_matrix), batches, false_failure_rate);
}

MeanTestResult CheckFisherMean(const EpisodicFisherEstimator& estimator, const EpisodicLqProblem& p,
                               const Eigen::MatrixXd& target_matrix,
                               const UnbiasedCheckOptions& o) {
  o.Validate();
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
