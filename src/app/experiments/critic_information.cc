#include "app/experiments/critic_information.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/experiments/parallel_for.h"
#include "natgrad/learners/nac_diagnostics.h"
#include "natgrad/learners/policy_improvement.h"
#include "natgrad/learners/trace.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "natgrad/rollout/gaussian_vector.h"

namespace natgrad::app {
namespace {

void RequireNoiseScales(const std::string& field, const std::vector<double>& scales) {
  RequireOptionAtLeast(field + ".size()", static_cast<long long>(scales.size()), 1);
  for (const double s : scales) RequireOptionIn(field, s, 0.0, INFINITY);
}

// One resampler per level, built in parallel.
std::vector<std::optional<CriticResampler>> Resamplers(const std::vector<double>& scales,
                                                       const CriticInformationOptions& o,
                                                       const GaussianLinearPolicy& policy,
                                                       std::uint64_t stream_offset) {
  std::vector<std::optional<CriticResampler>> resamplers(scales.size());
  ParallelFor(static_cast<int>(scales.size()), [&](int j) {
    resamplers[j].emplace(CartPoleWithNoiseScale(o.gamma, scales[j]), policy,
                          CartPoleAcceptableRegion{}, o.resampling,
                          RandomSeed{o.seed, stream_offset + static_cast<std::uint64_t>(j)});
  });
  return resamplers;
}

std::vector<CriticAngleLevel> MeasureAngles(const CriticInformationOptions& o) {
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const auto resamplers = Resamplers(o.angle_noise_scales, o, policy, 100);
  std::vector<CriticAngleLevel> levels;
  for (std::size_t j = 0; j < o.angle_noise_scales.size(); ++j) {
    const LinearQuadraticSystem system = CartPoleWithNoiseScale(o.gamma, o.angle_noise_scales[j]);
    const RandomSeed level_seed{o.seed, j};
    std::vector<std::vector<std::optional<double>>> angles(o.streams);
    ParallelFor(o.streams, [&](int i) {
      angles[i] = FrozenCriticAngles(system, policy, CartPoleAcceptableRegion{}, 0.0, o.checkpoints,
                                     level_seed.Substream(static_cast<std::uint64_t>(i)));
    });
    const CriticResampler& resampler = *resamplers[j];
    CriticAngleLevel level{o.angle_noise_scales[j], resampler.covariance().td_error_sd, {}};
    for (std::size_t k = 0; k < o.checkpoints.size(); ++k) {
      std::vector<double> at_k;  // a critic still singular counts as the worst, π
      for (const auto& a : angles) at_k.push_back(a[k].value_or(std::numbers::pi));
      const RandomSeed draws{o.seed, 200 + j};
      level.points.push_back(
          {o.checkpoints[k], Quantile(at_k, 0.5), MedianInterval(at_k, o.confidence),
           PredictedMedianAngle(resampler.covariance(), o.checkpoints[k], o.draws,
                                draws.Substream(2 * k)),
           ResampledMedianAngle(resampler, o.checkpoints[k], o.draws, draws.Substream(2 * k + 1))});
    }
    levels.push_back(std::move(level));
  }
  return levels;
}

// J(θ) ≤ bound, where J exists.
bool CostWithin(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy,
                double bound) {
  const std::optional<double> J = ClosedFormCost(system, policy);
  return J && *J <= bound;
}

std::vector<OptimumStepLevel> TestOptimumSteps(const CriticInformationOptions& o,
                                               const GaussianLinearPolicy& optimum) {
  const auto resamplers = Resamplers(o.optimum_noise_scales, o, optimum, 400);
  const Eigen::Index p = optimum.ParameterCount();
  std::vector<OptimumStepLevel> levels;
  for (std::size_t j = 0; j < o.optimum_noise_scales.size(); ++j) {
    const LinearQuadraticSystem system = CartPoleWithNoiseScale(o.gamma, o.optimum_noise_scales[j]);
    const double J_opt = reference::DiscountedCost(
        system, optimum.K(), Eigen::VectorXd::Constant(optimum.action_dim(), kPaperSigmaMin));
    const double bound = (1.0 + o.excess) * J_opt;
    const RandomSeed level_seed{o.seed, 300 + j};
    const PolicyImprovement improvement(system, optimum);
    std::vector<char> within(o.optimum_runs);
    ParallelFor(o.optimum_runs, [&](int i) {
      const std::optional<Eigen::VectorXd> w = FrozenCriticWeights(
          system, optimum, CartPoleAcceptableRegion{}, 0.0, {o.optimum_transitions},
          level_seed.Substream(static_cast<std::uint64_t>(i)))[0];
      within[i] =
          CostWithin(system, improvement.Improve(w.value_or(Eigen::VectorXd::Zero(p))), bound);
    });
    const CriticResampler& resampler = *resamplers[j];
    const CriticCovariance& c = resampler.covariance();
    const GaussianVector gaussian(c.exact_w,
                                  c.w_covariance / static_cast<double>(o.optimum_transitions));
    RandomEngine engine = RandomSeed{o.seed, 500 + j}.Engine();
    int gaussian_within = 0, resampled_within = 0;
    for (int k = 0; k < o.draws; ++k) {
      gaussian_within += CostWithin(system, improvement.Improve(gaussian.Draw(engine)), bound);
      resampled_within += CostWithin(
          system, improvement.Improve(resampler.DrawW(o.optimum_transitions, engine)), bound);
    }
    const int measured = static_cast<int>(std::count(within.begin(), within.end(), 1));
    levels.push_back({o.optimum_noise_scales[j],
                      reference::DiscountedLqReference(system, optimum).J() / J_opt - 1.0, measured,
                      o.optimum_runs, ProportionInterval(measured, o.optimum_runs, o.confidence),
                      static_cast<double>(gaussian_within) / o.draws,
                      static_cast<double>(resampled_within) / o.draws});
  }
  return levels;
}

}  // namespace

void CriticInformationOptions::Validate() const {
  RequireOptionIn("gamma", gamma, 0.0, 1.0, Bounds::kOpen);
  RequireNoiseScales("angle_noise_scales", angle_noise_scales);
  RequireNoiseScales("optimum_noise_scales", optimum_noise_scales);
  RequireOptionAtLeast("checkpoints.size()", static_cast<long long>(checkpoints.size()), 1);
  for (std::size_t k = 0; k < checkpoints.size(); ++k) {
    RequireOptionAtLeast("checkpoints", checkpoints[k],
                         k == 0 ? resampling.start_length : checkpoints[k - 1] + 1);
  }
  RequireOptionAtLeast("streams", streams, 1);
  RequireOptionAtLeast("optimum_transitions", optimum_transitions, resampling.start_length);
  RequireOptionAtLeast("optimum_runs", optimum_runs, 1);
  RequireOptionIn("optimum_eta", optimum_eta, -1e3, 1e3);
  RequireOptionPositive("excess", excess);
  RequireOptionAtLeast("draws", draws, 1);
  RequireOptionIn("confidence", confidence, 0.0, 1.0, Bounds::kOpen);
  ValidateMember("resampling", [&] { resampling.Validate(); });
}

CriticInformation RunCriticInformation(const CriticInformationOptions& options) {
  options.Validate();
  const LinearQuadraticSystem noise_free = CartPoleWithNoiseScale(options.gamma, 0.0);
  const Eigen::MatrixXd K = reference::SolveDiscountedRiccati(noise_free).K;
  const Eigen::Index m = K.rows();
  const GaussianLinearPolicy optimum(K, Eigen::VectorXd::Constant(m, options.optimum_eta),
                                     kPaperSigmaMin);
  return {MeasureAngles(options), TestOptimumSteps(options, optimum)};
}

}  // namespace natgrad::app
