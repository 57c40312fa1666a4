#include "app/report/estimator_quality_section.h"

#include <optional>
#include <string>
#include <vector>

#include "app/experiments/estimator_quality.h"
#include "app/report/angle_table.h"

namespace natgrad::app::report {
namespace {

struct Problem {
  std::string id, label;
  AngleSweep sweep;
};

}  // namespace

ReportSection EstimatorQualitySection(const ReportOptions& options) {
  const int repetitions = options.quick ? 5 : 21;
  ReportSection s;
  s.id = "estimators";
  s.title = "Estimator quality: angle to the true direction against episodes";
  HtmlTable within{{"problem", "estimator", "fewest episodes with median angle ≤ 45°"}, {}};
  const std::vector<int> cart_pole_episodes =
      options.quick ? std::vector<int>{20, 200} : std::vector<int>{20, 50, 200, 500, 2000, 5000};
  const std::vector<int> reaching_episodes =
      options.quick ? std::vector<int>{12, 50} : std::vector<int>{12, 20, 50, 100, 200, 500, 1000};
  const Problem problems[] = {
      {"cartpole", "cart-pole, centre policy, 1 s episodes",
       CartPoleEstimatorQuality(cart_pole_episodes, repetitions, options.seed)},
      {"reaching", "reaching task, one DOF, w = w*/2",
       ReachingEstimatorQuality(reaching_episodes, repetitions, options.seed)}};
  for (const Problem& p : problems) {
    DataTable table = AngleTable(p.id + "_angles", "episodes", p.sweep);
    for (std::size_t k = 0; k < p.sweep.estimators.size(); ++k) {
      const std::string& estimator = p.sweep.estimators[k];
      const std::optional<int> episodes = p.sweep.FirstSizeWithin(k, 45.0);
      if (episodes) s.headline[p.id + "_" + estimator + "_episodes_to_45deg"] = *episodes;
      within.rows.push_back({p.label, estimator,
                             episodes ? std::to_string(*episodes)
                                      : "not within " + std::to_string(p.sweep.sizes.back())});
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

}  // namespace natgrad::app::report
