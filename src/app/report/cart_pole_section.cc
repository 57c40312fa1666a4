#include "app/report/cart_pole_section.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "app/experiments/cart_pole_experiment.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/riccati_equation.h"

namespace natgrad::app::report {
namespace {

constexpr double kFigureTwoGamma = 0.99;

// Per update index, the quartiles of the relative excess cost J/J* − 1 over the policies (a
// finished trace keeps its last J; an unstable policy's excess is +∞).
void AddQuartiles(DataTable& table, const std::vector<LearnerSummary>& runs, double J_opt,
                  int column) {
  std::size_t updates = 0;
  for (const LearnerSummary& run : runs) updates = std::max(updates, run.trace.size());
  if (table.rows.size() < updates) table.rows.resize(updates, std::vector<double>(10, NAN));
  for (std::size_t u = 0; u < updates; ++u) {
    std::vector<double> ratio;
    for (const LearnerSummary& run : runs) {
      const TracePoint& p = run.trace[std::min(u, run.trace.size() - 1)];
      ratio.push_back(p.J ? *p.J / J_opt - 1.0 : std::numeric_limits<double>::infinity());
    }
    const std::array<double, 3> q = Quartiles(std::move(ratio));
    table.rows[u][0] = static_cast<double>(u);
    for (int k = 0; k < 3; ++k) table.rows[u][column + k] = q[k];
  }
}

DataTable ParameterTrace(const std::string& name, const Trace& trace, double sigma_min) {
  DataTable table{name, {"minutes", "K1", "K2", "K3", "K4", "sigma"}, {}, 0};
  for (const TracePoint& p : trace) {
    const double eta = p.theta(4);
    table.rows.push_back({p.seconds / 60.0, p.theta(0), p.theta(1), p.theta(2), p.theta(3),
                          sigma_min + 1.0 / (1.0 + std::exp(eta))});
  }
  return table;
}

void Headline(ReportSection& s, const std::string& key, const ConvergenceSummary& c) {
  s.headline[key + "_fraction"] = c.fraction_within_1pct_10min;
  if (c.median_minutes_to_1pct) s.headline[key + "_median_minutes"] = *c.median_minutes_to_1pct;
}

// The share within 1 % by the end of runs of `minutes` (at most the paper's 10), and the median.
std::string Minutes(const ConvergenceSummary& c, double minutes) {
  char text[112];
  const double by = std::min(minutes, 10.0);
  if (c.median_minutes_to_1pct) {
    std::snprintf(text, sizeof text, "%.0f %% within 1 %% by %g min, median %.2f min",
                  100.0 * c.fraction_within_1pct_10min, by, *c.median_minutes_to_1pct);
  } else {
    std::snprintf(text, sizeof text, "%.0f %% within 1 %% by %g min, median not reached",
                  100.0 * c.fraction_within_1pct_10min, by);
  }
  return text;
}

std::string StepText(double alpha) {
  char text[16];
  std::snprintf(text, sizeof text, "%g", alpha);
  return text;
}

// The vanilla step's rule and the paper's ratio of the vanilla gradient's time to NAC's (over
// 2 hours against under 10 minutes) next to the measured ratio of the medians.
std::string VanillaRatio(const CartPoleExperiment& e) {
  std::string text =
      "Every method's step follows a stated rule: NAC and the true natural gradient take "
      "&alpha; = 50 on w within a Fisher trust region of 0.5 (the largest &alpha; of {50, 250, "
      "500} with which the true natural gradient converges instead of entering a limit "
      "cycle); the vanilla gradient takes the best fixed &alpha; of the grid " +
      std::string(CartPoleExperimentOptions::kPairedVanillaGrid) +
      " by median minutes to 1 % at NAC's update times, measured once at seed 1 "
      "(docs/learners.md). The paper's ratio "
      "of the vanilla gradient's time to NAC's is over 12 (over 2 hours against under 10 "
      "minutes); measured, ";
  const auto& nac = e.summary.median_minutes_to_1pct;
  const auto& vanilla = e.paired_vanilla_summary.median_minutes_to_1pct;
  if (nac && vanilla) {
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, "%.2f (median %.2f against %.2f minutes).", *vanilla / *nac,
                  *vanilla, *nac);
    text += ratio;
  } else {
    text += "no ratio: a median was not reached.";
  }
  return text;
}

}  // namespace

ReportSection CartPoleSection(const ReportOptions& options) {
  CartPoleExperimentOptions o;
  o.gamma = kFigureTwoGamma;
  o.noise_scale = 0.0;
  o.policies = options.quick ? 6 : 100;
  o.minutes = options.quick ? 1.0 : 10.0;
  o.seed = options.seed;
  o.paired_baselines = true;
  o.work_sharing = options.work_sharing;
  const CartPoleExperiment e = RunCartPoleExperiment(o);
  CartPoleExperimentOptions noisy = o;
  noisy.noise_scale = 1.0;
  noisy.paired_baselines = false;
  noisy.policies = options.quick ? 4 : 100;
  const CartPoleExperiment n = RunCartPoleExperiment(noisy);
  const Eigen::MatrixXd K_star = reference::SolveDiscountedRiccati(CartPole(kFigureTwoGamma)).K;

  ReportSection s;
  s.id = "cartpole";
  s.title = "Figure 2: the cart-pole, NAC against the true gradients";
  DataTable quartiles{
      "fig2c_cost",
      {"update", "nac_q25", "nac_median", "nac_q75", "vanilla_q25", "vanilla_median", "vanilla_q75",
       "natural_q25", "natural_median", "natural_q75"},
      {},
      0};
  AddQuartiles(quartiles, e.runs, e.summary.J_opt, 1);
  AddQuartiles(quartiles, e.paired_vanilla, e.summary.J_opt, 4);
  AddQuartiles(quartiles, e.paired_natural, e.summary.J_opt, 7);
  s.data.push_back(std::move(quartiles));
  s.data.push_back(ParameterTrace("fig2b_nac", e.runs.front().trace, kPaperSigmaMin));
  s.data.push_back(ParameterTrace("fig2b_vanilla", e.paired_vanilla.front().trace, kPaperSigmaMin));

  std::string k_lines;
  for (int i = 0; i < 4; ++i) {
    k_lines += ", " + std::to_string(K_star(0, i)) + " with lines dt 3 lc rgb 'gray' notitle";
  }
  const std::string common = "set datafile separator ','\nset key outside right\n";
  s.figures.push_back(
      {"fig2b_gain",
       "Figure 2(b): the gains K<sub>1</sub>&hellip;K<sub>4</sub> of the first initial policy "
       "over simulated minutes, NAC (solid) and the true vanilla gradient at NAC's update times "
       "(dashed); grey dotted lines: K*.",
       common +
           "set xlabel 'simulated minutes'\nset ylabel 'gain'\nplot "
           "for [i=2:5] 'fig2b_nac.csv' skip 1 using 1:i with lines lw 2 lc i-1 "
           "title sprintf('NAC K%d', i-1), "
           "for [i=2:5] 'fig2b_vanilla.csv' skip 1 using 1:i with lines dt 2 lc i-1 "
           "title sprintf('vanilla K%d', i-1)" +
           k_lines + "\n"});
  s.figures.push_back(
      {"fig2b_sigma", "Figure 2(b), continued: the exploration &sigma; of the same run.",
       common + "set xlabel 'simulated minutes'\nset ylabel 'sigma'\nplot "
                "'fig2b_nac.csv' skip 1 using 1:6 with lines lw 2 title 'NAC', "
                "'fig2b_vanilla.csv' skip 1 using 1:6 with lines dt 2 title 'true vanilla'\n"});
  s.figures.push_back(
      {"fig2c_cost",
       "Figure 2(c): the relative excess cost J/J* &minus; 1 against the number of updates over "
       "the " +
           std::to_string(o.policies) + " initial policies: median (line) and interquartile band.",
       common + "set logscale y\nset xlabel 'updates'\nset ylabel 'J / J* - 1'\n"
                "set style fill transparent solid 0.2 noborder\nplot "
                "'fig2c_cost.csv' skip 1 using 1:2:4 with filledcurves lc 1 notitle, "
                "'' skip 1 using 1:3 with lines lw 2 lc 1 title 'NAC', "
                "'' skip 1 using 1:5:7 with filledcurves lc 2 notitle, "
                "'' skip 1 using 1:6 with lines lw 2 lc 2 title 'true vanilla', "
                "'' skip 1 using 1:8:10 with filledcurves lc 3 notitle, "
                "'' skip 1 using 1:9 with lines lw 2 lc 3 title 'true natural', "
                "0.01 with lines dt 3 lc rgb 'gray' title 'within 1 %'\n"});
  s.text =
      "<p>" + std::to_string(o.policies) + " initial policies drawn as in the paper, " +
      std::to_string(static_cast<int>(o.minutes)) +
      (o.minutes == 1.0 ? " simulated minute" : " simulated minutes") +
      " each at 60 Hz, &gamma; = 0.99, deterministic transitions. NAC: " +
      Minutes(e.summary, o.minutes) +
      "; true vanilla gradient (&alpha; = " + StepText(o.paired_vanilla_step) +
      ") at NAC's update times: " + Minutes(e.paired_vanilla_summary, o.minutes) +
      "; true natural gradient at the same times: " + Minutes(e.paired_natural_summary, o.minutes) +
      ". " + VanillaRatio(e) + " With the paper's transition noise NAC gets " +
      Minutes(n.summary, o.minutes) +
      ": its LSTD-Q critic's TD noise swamps the advantage (docs/learners.md).</p>";
  s.headline["J_opt"] = e.summary.J_opt;
  for (int i = 0; i < 4; ++i) s.headline[std::string("K") + char('1' + i)] = K_star(0, i);
  Headline(s, "nac", e.summary);
  Headline(s, "vanilla", e.paired_vanilla_summary);
  s.headline["vanilla_step"] = o.paired_vanilla_step;
  Headline(s, "natural", e.paired_natural_summary);
  Headline(s, "noisy_nac", n.summary);
  s.headline["policies"] = o.policies;
  s.headline["minutes"] = o.minutes;
  return s;
}

}  // namespace natgrad::app::report
