#include "natgrad/report/footnote_two_section.h"

#include <optional>
#include <string>
#include <vector>

#include "natgrad/experiments/footnote_two.h"
#include "natgrad/report/angle_table.h"

namespace natgrad::report {
namespace {

constexpr const char* kNames[] = {"REINFORCE", "GPOMDP", "eNAC", "NAC (LSTD-Q(0.5))"};

}  // namespace

ReportSection FootnoteTwoSection(const ReportOptions& options) {
  const std::vector<int> samples =
      options.quick ? std::vector<int>{100, 1000}
                    : std::vector<int>{100, 200, 500, 1000, 2000, 5000, 10000, 20000};
  const int repetitions = options.quick ? 5 : 51;
  const AngleSweep sweep = FootnoteTwoAngles(samples, repetitions, options.seed);
  ReportSection s;
  s.id = "footnote2";
  s.title = "Footnote 2: samples to come within 45° on a three-state MDP";
  HtmlTable t{{"estimator", "samples for a median angle ≤ 45°", "paper (footnote 2)"}, {}};
  for (std::size_t k = 0; k < sweep.estimators.size(); ++k) {
    const std::optional<int> needed = sweep.FirstSizeWithin(k, 45.0);
    if (needed) s.headline[sweep.estimators[k] + "_samples_to_45deg"] = *needed;
    t.rows.push_back(
        {kNames[k],
         needed ? std::to_string(*needed) : "more than " + std::to_string(samples.back()),
         k == 0 ? "about 1000 (Baxter et al.'s policy-gradient estimate)"
                : (k == 3 ? "Gullapalli's estimator: fewer than 20" : "-")});
  }
  s.tables.push_back(std::move(t));
  s.data.push_back(AngleTable("footnote2_angles", "samples", sweep));
  s.text =
      "<p>ThreeStateChain(): three states in a row, actions right/left succeed with "
      "probability 0.8, cost 1 per step outside the last state, &gamma; = 0.95, the "
      "uniformly random Gibbs policy; a chain of that kind, not the exact MDP of Baxter et "
      "al. Samples are transitions: episodes of " +
      std::to_string(kFootnoteTwoEpisodeSteps) +
      " steps for REINFORCE, GPOMDP and eNAC, "
      "one continuing stream for NAC's LSTD-Q(0.5) critic. Median over " +
      std::to_string(repetitions) +
      " repetitions per size; targets and metrics as in the "
      "estimator-quality section.</p>";
  s.figures.push_back(
      {"footnote2_angles",
       "Median angle to the exact target against samples on the three-state chain; dotted: "
       "45&deg;.",
       "set datafile separator ','\nset key outside right\nset logscale x\n"
       "set xlabel 'samples (transitions)'\nset ylabel 'angle (degrees)'\nset yrange [0:100]\n"
       "plot 'footnote2_angles.csv' skip 1 using 1:2 with linespoints lw 2 title 'REINFORCE', "
       "'' skip 1 using 1:3 with linespoints lw 2 title 'GPOMDP', "
       "'' skip 1 using 1:4 with linespoints lw 2 title 'eNAC', "
       "'' skip 1 using 1:5 with linespoints lw 2 title 'NAC critic', "
       "45 with lines dt 3 lc rgb 'gray' notitle\n"});
  return s;
}

}  // namespace natgrad::report
