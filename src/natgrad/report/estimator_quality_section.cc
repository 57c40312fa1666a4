#include "natgrad/report/estimator_quality_section.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>

#include "natgrad/dmp/reaching_task.h"
#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/math/angles.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/open_loop_lq_reference.h"
#include "natgrad/rollout/episode.h"

namespace natgrad::report {
namespace {

constexpr double kCartPoleGamma = 0.99;
constexpr int kCartPoleHorizon = 59;  // 1 s at 60 Hz
constexpr const char* kEstimators[] = {"reinforce", "gpomdp", "enac"};

struct Problem {
  std::string id, label;
  double gamma;
  Eigen::VectorXd gradient, natural;  // the targets of REINFORCE/GPOMDP and of eNAC
  Eigen::MatrixXd fisher;             // the metric in which eNAC's angle is measured
  std::function<EpisodeScores(RandomEngine&)> sample;
  std::vector<int> sizes;
};

// Median angles (degrees) per batch size; batch b of size i draws episode e from
// RandomStream(seed, (i·R + b)·10⁶ + e).
DataTable Angles(const Problem& p, int repetitions, std::uint64_t seed) {
  DataTable table{p.id + "_angles", {"episodes", "reinforce_deg", "gpomdp_deg", "enac_deg"}, {}, 0};
  table.rows.assign(p.sizes.size(), std::vector<double>(4, 0.0));
#pragma omp parallel for schedule(dynamic)
  for (std::size_t i = 0; i < p.sizes.size(); ++i) {
    std::vector<std::vector<double>> angles(3);
    for (int r = 0; r < repetitions; ++r) {
      std::vector<EpisodeScores> batch;
      for (int e = 0; e < p.sizes[i]; ++e) {
        RandomEngine engine =
            RandomStream(seed, (static_cast<std::uint64_t>(i) * repetitions + r) * 1000000 + e);
        batch.push_back(p.sample(engine));
      }
      angles[0].push_back(
          Degrees(Angle(EstimateReinforce(batch, Baseline::kOptimal).gradient, p.gradient)));
      angles[1].push_back(
          Degrees(Angle(EstimateGpomdp(batch, Baseline::kOptimal).gradient, p.gradient)));
      angles[2].push_back(Degrees(MetricAngle(
          EstimateEpisodicNac(batch, p.gamma, EnacBaseline::kConstant).w, p.natural, p.fisher)));
    }
    table.rows[i][0] = p.sizes[i];
    for (int k = 0; k < 3; ++k) table.rows[i][k + 1] = Quartiles(angles[k])[1];
  }
  return table;
}

Problem CartPoleProblem(bool quick) {
  const LinearQuadraticSystem system = CartPole(kCartPoleGamma);
  const GaussianLinearPolicy policy = CartPoleCentrePolicy();
  const reference::FiniteHorizonLqReference ref(system, policy, kCartPoleHorizon);
  const auto sampler = std::make_shared<EpisodeSampler>(system, policy);
  return {"cartpole",
          "cart-pole, centre policy, 1 s episodes",
          kCartPoleGamma,
          ref.Gradient(),
          ref.EpisodicNacLimit(),
          ref.Fisher(),
          [sampler, policy](RandomEngine& engine) {
            return ScoreEpisode(sampler->Sample(kCartPoleHorizon, engine), policy, kCartPoleGamma);
          },
          quick ? std::vector<int>{20, 200} : std::vector<int>{20, 50, 200, 500, 2000, 5000}};
}

Problem ReachingProblem(bool quick) {
  const DmpConstants c;
  const auto task = std::make_shared<ReachingTask>(
      MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), 0.5, 0.005, 100), 0.0, 1.0,
      ReachingCostWeights{}, ForcingExploration::kFeatureSpan, 3.0);
  const reference::OpenLoopLqReference ref(task->LqProblem());
  const Eigen::VectorXd w = 0.5 * ref.Minimiser();
  return {"reaching",
          "reaching task, one DOF, w = w*/2",
          1.0,
          ref.Gradient(w),
          ref.NaturalGradient(w),
          ref.Fisher(),
          [task, w](RandomEngine& engine) { return task->Sample(w, engine).scored; },
          quick ? std::vector<int>{12, 50} : std::vector<int>{12, 20, 50, 100, 200, 500, 1000}};
}

}  // namespace

ReportSection EstimatorQualitySection(const ReportOptions& options) {
  const int repetitions = options.quick ? 5 : 21;
  ReportSection s;
  s.id = "estimators";
  s.title = "Estimator quality: angle to the true direction against episodes";
  HtmlTable within{{"problem", "estimator", "fewest episodes with median angle ≤ 45°"}, {}};
  for (const Problem& p : {CartPoleProblem(options.quick), ReachingProblem(options.quick)}) {
    DataTable table = Angles(p, repetitions, options.seed);
    for (int k = 0; k < 3; ++k) {
      const std::optional<double> episodes = FirstRowAtMost(table, k + 1, 45.0);
      if (episodes) s.headline[p.id + "_" + kEstimators[k] + "_episodes_to_45deg"] = *episodes;
      within.rows.push_back({p.label, kEstimators[k],
                             episodes ? std::to_string(static_cast<int>(*episodes))
                                      : "not within " + std::to_string(p.sizes.back())});
    }
    s.figures.push_back(
        {table.name,
         "Median angle between estimate and target against the number of episodes, " + p.label +
             "; the dotted line is 45&deg;.",
         "set datafile separator ','\nset key outside right\nset logscale x\n"
         "set xlabel 'episodes'\nset ylabel 'angle (degrees)'\nset yrange [0:180]\nplot '" +
             table.name +
             ".csv' skip 1 using 1:2 with linespoints lw 2 title 'REINFORCE', "
             "'' skip 1 using 1:3 with linespoints lw 2 title 'GPOMDP', "
             "'' skip 1 using 1:4 with linespoints lw 2 title 'eNAC', "
             "45 with lines dt 3 lc rgb 'gray' notitle\n"});
    s.data.push_back(std::move(table));
  }
  s.tables.push_back(std::move(within));
  s.text = "<p>Median over " + std::to_string(repetitions) +
           " independent batches per size. REINFORCE and GPOMDP (optimal baselines) estimate "
           "the vanilla gradient, compared by the Euclidean angle; eNAC (Table 2) the natural "
           "gradient, compared by the angle in the Fisher metric F (summed over the episode), "
           "the metric in which it is the steepest direction: F<sup>-1</sup>&nabla;J "
           "on the reaching task, and on the discounted cart-pole episode its finite-horizon "
           "form (&Sigma;<sub>t</sub>&gamma;<sup>2t</sup>F<sub>t</sub>)<sup>-1</sup>"
           "&Sigma;<sub>t</sub>&gamma;<sup>2t</sup>&part;<sub>t</sub>J (docs/estimators.md). "
           "On the cart-pole's 1 s episodes every estimator's noise dwarfs the gradient of "
           "the centre policy: this is why the episodic learners fail there "
           "(docs/learners.md). On the reaching task the exploration perturbs the weights once "
           "per episode, so GPOMDP's per-step credit is REINFORCE's.</p>";
  return s;
}

}  // namespace natgrad::report
