#include "app/report/footnote_two_section.h"

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/experiments/footnote_two.h"
#include "app/report/angle_table.h"

namespace natgrad::app::report {
namespace {

constexpr double kPapersBeta = 0.95;  // "a discount factor of 0.95"

std::string Degrees1(double degrees) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f°", degrees);
  return text;
}

// The paper's figure for a row, if it gives one.
std::string PapersFigure(double beta) {
  if (beta == kPapersBeta) return "about 1000 (Baxter et al.)";
  if (beta == 0.0) return "Gullapalli's estimator: fewer than 20";
  return "-";
}

}  // namespace

ReportSection FootnoteTwoSection(const ReportOptions& options) {
  const std::vector<double> betas = {0.0, 0.4, 0.8, 0.9, 0.95, 0.99};
  const std::vector<int> samples =
      options.quick ? std::vector<int>{100, 1000}
                    : std::vector<int>{10,   20,   50,    100,   200,   500,   1000,
                                       2000, 5000, 10000, 20000, 50000, 100000};
  const int repetitions = options.quick ? 5 : 51;
  const FootnoteTwo f = RunFootnoteTwo(betas, samples, repetitions, options.seed);
  ReportSection s;
  s.id = "footnote2";
  s.title = "Footnote 2: samples to come within 45° on Baxter et al.'s three-state MDP";
  HtmlTable t{{"estimator", "exact angle of its limit to ∇η", "samples for a median angle ≤ 45°",
               "paper (footnote 2)"},
              {}};
  const std::size_t nac = f.sweep.estimators.size() - 1;
  for (std::size_t k = 0; k < f.sweep.estimators.size(); ++k) {
    const std::optional<int> needed = f.sweep.FirstSizeWithin(k, 45.0);
    if (needed) s.headline[f.sweep.estimators[k] + "_samples_to_45deg"] = *needed;
    const std::string measured =
        needed ? std::to_string(*needed) : "more than " + std::to_string(samples.back());
    if (k == nac) {
      t.rows.push_back({"NAC's LSTD-Q(0.5) critic, γ = 0.95 (against (1 − γ)F⁻¹∇J)",
                        "0° (consistent)", measured, "-"});
      continue;
    }
    s.headline[f.sweep.estimators[k] + "_exact_deg"] = f.exact_degrees[k];
    char label[64];
    std::snprintf(label, sizeof label, "GPOMDP, β = %g%s", f.betas[k],
                  f.betas[k] == 0.0 ? " (immediate credit)" : "");
    t.rows.push_back({label, Degrees1(f.exact_degrees[k]), measured, PapersFigure(f.betas[k])});
  }
  s.tables.push_back(std::move(t));
  s.data.push_back(AngleTable("footnote2_angles", "samples", f.sweep));
  s.text =
      "<p>The MDP of Baxter, Bartlett &amp; Weaver (2001), as coded in Aberdeen's libpg: states "
      "A, B, C, two actions, rewards 1, &minus;1, 8 on arrival, the logistic policy on two "
      "features at &theta; = 0, the average-reward criterion &eta; of that work. GPOMDP runs "
      "on one continuing stream with the eligibility discount &beta; (the paper's \"discount "
      "factor\"); it converges to &nabla;<sub>&beta;</sub>&eta;, not to &nabla;&eta;, so its "
      "angle to the true gradient cannot fall below the exact angle of the second column, "
      "computed by AverageCostMdpReference. &beta; = 0 credits each reward to the last action "
      "alone, the assumption &nabla;d<sup>&pi;</sup> &asymp; 0 of Gullapalli's estimator "
      "(section 2.2). NAC's critic sees the same stream (every estimator does, per "
      "repetition) and is compared with its own exact target in the Fisher metric. Median "
      "over " +
      std::to_string(repetitions) + " repetitions per number of samples (transitions).</p>";
  std::string plot =
      "set datafile separator ','\nset key outside right\nset logscale x\n"
      "set xlabel 'samples (transitions)'\nset ylabel 'angle (degrees)'\nset yrange [0:100]\n"
      "plot ";
  for (std::size_t k = 0; k < f.sweep.estimators.size(); ++k) {
    char series[160];
    if (k == nac) {
      std::snprintf(series, sizeof series,
                    "'' skip 1 using 1:%zu with linespoints lw 2 title 'NAC critic', ", k + 2);
    } else {
      std::snprintf(series, sizeof series,
                    "%s skip 1 using 1:%zu with linespoints lw 2 title 'GPOMDP beta %g', ",
                    k == 0 ? "'footnote2_angles.csv'" : "''", k + 2, f.betas[k]);
    }
    plot += series;
  }
  plot += "45 with lines dt 3 lc rgb 'gray' notitle\n";
  s.figures.push_back({"footnote2_angles",
                       "Median angle to the true gradient &nabla;&eta; (GPOMDP, by &beta;) and of "
                       "NAC's critic to its target, against samples; dotted: 45&deg;.",
                       plot});
  return s;
}

}  // namespace natgrad::app::report
