#include "app/experiments/estimator_quality.h"

#include <functional>
#include <utility>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/math/angles.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/rollout/episode.h"

namespace natgrad::app {
namespace {

constexpr double kCartPoleGamma = 0.99;
constexpr int kCartPoleHorizon = 59;  // 1 s at 60 Hz
constexpr std::uint64_t kStreamsPerRepetition = 1'000'000;

struct Targets {
  double gamma;
  Eigen::VectorXd gradient, natural;  // the targets of REINFORCE/GPOMDP and of eNAC
  Eigen::MatrixXd fisher;             // the metric of eNAC's angle
};

AngleSweep Sweep(const Targets& t, const std::function<EpisodeScores(RandomEngine&)>& sample,
                 std::vector<int> episodes, int repetitions, std::uint64_t seed) {
  return SweepAngles(
      {"reinforce", "gpomdp", "enac"},
      [&](int size, RandomSeed repetition) {
        const RandomSeed first{repetition.seed, repetition.stream * kStreamsPerRepetition};
        std::vector<EpisodeScores> batch;
        for (int e = 0; e < size; ++e) {
          RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
          batch.push_back(sample(engine));
        }
        return std::vector<double>{
            Angle(EstimateReinforce(batch, Baseline::kOptimal).gradient, t.gradient),
            Angle(EstimateGpomdp(batch, Baseline::kOptimal).gradient, t.gradient),
            MetricAngle(EstimateEpisodicNac(batch, t.gamma, EnacBaseline::kConstant).w, t.natural,
                        t.fisher)};
      },
      std::move(episodes), repetitions, seed);
}

}  // namespace

AngleSweep CartPoleEstimatorQuality(std::vector<int> episodes, int repetitions,
                                    std::uint64_t seed) {
  const LinearQuadraticSystem system = CartPole(kCartPoleGamma);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const reference::FiniteHorizonLqReference ref(system, policy, kCartPoleHorizon);
  const EpisodeSampler sampler(system, policy);
  return Sweep(
      {kCartPoleGamma, ref.Gradient(), ref.EpisodicNacLimit(), ref.Fisher()},
      [&](RandomEngine& engine) {
        return ScoreEpisode(sampler.Sample(kCartPoleHorizon, engine), policy, kCartPoleGamma);
      },
      std::move(episodes), repetitions, seed);
}

AngleSweep ReachingEstimatorQuality(std::vector<int> episodes, int repetitions,
                                    std::uint64_t seed) {
  const ReachingTask task = UnitReach();
  const reference::OpenLoopLqReference ref(task.LqProblem());
  const Eigen::VectorXd w = 0.5 * ref.Minimiser();
  return Sweep(
      {1.0, ref.Gradient(w), ref.NaturalGradient(w), ref.Fisher()},
      [&](RandomEngine& engine) { return task.Sample(w, engine).scored; }, std::move(episodes),
      repetitions, seed);
}

}  // namespace natgrad::app
