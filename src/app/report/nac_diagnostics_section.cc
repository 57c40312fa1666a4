#include "app/report/nac_diagnostics_section.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/experiments/cart_pole_experiment.h"
#include "app/experiments/parallel_for.h"
#include "natgrad/learners/nac_diagnostics.h"
#include "natgrad/math/angles.h"
#include "natgrad/model/cart_pole.h"

namespace natgrad::app::report {
namespace {

constexpr double kNoisyCartPoleGamma = 0.99;

struct NoiseLevel {
  const char* label;  // headline key part
  const char* name;   // for people
  double scale;       // Σ_T = scale · 0.01Σ_0
};
// The critic figure's noise levels.
constexpr NoiseLevel kCriticNoise[] = {
    {"paper", "the paper's", 1.0}, {"0.01x", "0.01 × the paper's", 0.01}, {"none", "none", 0.0}};
// The sweep of NAC as run, from the paper's Σ_T down to none.
constexpr NoiseLevel kSweepNoise[] = {{"paper", "the paper's", 1.0},
                                      {"1/60x", "1/60 × the paper's", 1.0 / 60.0},
                                      {"1e-6x", "1e-6 × the paper's", 1e-6},
                                      {"1e-8x", "1e-8 × the paper's", 1e-8},
                                      {"1e-10x", "1e-10 × the paper's", 1e-10},
                                      {"none", "none", 0.0}};
// "Within 1 %, 5 %, 10 % of J*".
constexpr double kExcess[] = {0.01, 0.05, 0.10};

}  // namespace

ReportSection NacDiagnosticsSection(const ReportOptions& options) {
  const int policies = options.quick ? 2 : 30;
  const std::vector<long long> checkpoints =
      options.quick ? std::vector<long long>{300, 1000}
                    : std::vector<long long>{100, 300, 1000, 3000, 10000, 36000};
  ReportSection s;
  s.id = "nac_diagnostics";
  s.title = "NAC on the noisy cart-pole: critic and step directions";

  // Critic with the actor frozen: median angle per checkpoint, per noise level.
  DataTable critic{"nac_critic_angles", {"transitions"}, {}, 0};
  for (const NoiseLevel& noise : kCriticNoise) {
    critic.columns.push_back(std::string(noise.label) + "_deg");
  }
  critic.rows.assign(checkpoints.size(), std::vector<double>(1 + std::size(kCriticNoise)));
  HtmlTable budget{
      {"transition noise",
       "critic's median angle after " + std::to_string(checkpoints.back()) + " transitions",
       "initial policies within 45°"},
      {}};
  for (std::size_t c = 0; c < std::size(kCriticNoise); ++c) {
    const NoiseLevel& noise = kCriticNoise[c];
    const LinearQuadraticSystem system = CartPoleWithNoiseScale(kNoisyCartPoleGamma, noise.scale);
    const std::vector<GaussianLinearPolicy> initial =
        DrawPaperInitialPolicies(system, policies, options.seed);
    std::vector<std::vector<std::optional<double>>> angles(policies);
    ParallelFor(policies, [&](int i) {
      angles[i] =
          FrozenCriticAngles(system, initial[i], CartPoleAcceptableRegion{}, 0.0, checkpoints,
                             RandomSeed{options.seed, static_cast<std::uint64_t>(i)});
    });
    for (std::size_t k = 0; k < checkpoints.size(); ++k) {
      std::vector<double> at_k;  // a critic whose A is still singular counts as the worst, π
      for (const auto& a : angles) at_k.push_back(a[k].value_or(std::numbers::pi));
      critic.rows[k][0] = static_cast<double>(checkpoints[k]);
      critic.rows[k][c + 1] = Degrees(Quartiles(at_k)[1]);
    }
    const double median = critic.rows.back()[c + 1] / Degrees(1.0);
    const double within =
        static_cast<double>(std::count_if(
            angles.begin(), angles.end(),
            [](const auto& a) { return a.back() && *a.back() <= std::numbers::pi / 4; })) /
        policies;
    budget.rows.push_back({noise.name, DegreesText(median), Percent(within)});
    s.headline[std::string("critic_") + noise.label + "_median_deg"] = Degrees(median);
    s.headline[std::string("critic_") + noise.label + "_within_45deg_share"] = within;
  }
  s.headline["critic_transitions"] = static_cast<double>(checkpoints.back());
  s.data.push_back(std::move(critic));
  s.figures.push_back(
      {"nac_critic_angles",
       "LSTD-Q(0)'s w against the exact compatible weights (1 &minus; "
       "&gamma;)F<sup>-1</sup>&nabla;J, "
       "actor frozen at each of " +
           std::to_string(policies) +
           " initial policies: median angle in the Fisher metric against the transitions spent "
           "(" +
           std::to_string(checkpoints.back()) +
           " at the last point; 36 000 is the whole 10-minute budget); the dotted line is "
           "45&deg;.",
       "set datafile separator ','\nset key outside right\nset logscale x\n"
       "set xlabel 'transitions'\nset ylabel 'angle (degrees)'\nset yrange [0:180]\nplot "
       "'nac_critic_angles.csv' skip 1 using 1:2 with linespoints lw 2 title 'paper noise', "
       "'' skip 1 using 1:3 with linespoints lw 2 title '0.01 x paper', "
       "'' skip 1 using 1:4 with linespoints lw 2 title 'none', "
       "45 with lines dt 3 lc rgb 'gray' notitle\n"});
  s.tables.push_back(std::move(budget));

  // NAC's steps in the 10-minute experiment.
  HtmlTable steps{{"transition noise", "updates per policy",
                   "step angle to the natural "
                   "descent: quartiles",
                   "median gain-step length in the exact F", "ascent steps (> 90°)",
                   "within 1 % / 5 % / 10 % of J* by the end", "unstable at the end"},
                  {}};
  for (const NoiseLevel& noise : kSweepNoise) {
    CartPoleExperimentOptions o;
    o.gamma = kNoisyCartPoleGamma;
    o.noise_scale = noise.scale;
    o.policies = options.quick ? 2 : 100;
    o.minutes = options.quick ? 1.0 : 10.0;
    o.seed = options.seed;
    o.work_sharing = options.work_sharing;
    const CartPoleExperiment e = RunCartPoleExperiment(o);
    const LinearQuadraticSystem system = CartPoleWithNoiseScale(kNoisyCartPoleGamma, noise.scale);
    std::vector<std::vector<NaturalStepComparison>> comparisons(e.runs.size());
    ParallelFor(static_cast<int>(e.runs.size()), [&](int i) {
      comparisons[i] = CompareWithNaturalSteps(system, e.runs[i].trace, kPaperSigmaMin);
    });
    std::vector<double> angles, lengths;
    for (const auto& run : comparisons) {
      for (const NaturalStepComparison& step : run) {
        angles.push_back(step.angle);
        lengths.push_back(step.fisher_length);
      }
    }
    const auto unstable = std::count_if(e.runs.begin(), e.runs.end(),
                                        [](const LearnerSummary& run) { return !run.completed(); });
    const std::array<double, 3> q = Quartiles(angles);
    const double length = Quartiles(lengths)[1];
    const double ascent =
        static_cast<double>(std::count_if(angles.begin(), angles.end(),
                                          [](double a) { return a > std::numbers::pi / 2; })) /
        static_cast<double>(angles.size());
    char length_text[16];
    std::snprintf(length_text, sizeof length_text, "%.2f", length);
    std::string within;
    for (const double excess : kExcess) {
      const auto arrived =
          std::count_if(e.runs.begin(), e.runs.end(), [&](const LearnerSummary& r) {
            return MinutesToReach(r.trace, (1.0 + excess) * e.summary.J_opt).has_value();
          });
      const double share = static_cast<double>(arrived) / static_cast<double>(o.policies);
      within += (within.empty() ? "" : " / ") + Percent(share);
      char key[64];
      std::snprintf(key, sizeof key, "sweep_%s_within_%.0fpct_share", noise.label, 100.0 * excess);
      s.headline[key] = share;
    }
    steps.rows.push_back({noise.name, std::to_string(angles.size() / o.policies),
                          DegreesText(q[0]) + ", " + DegreesText(q[1]) + ", " + DegreesText(q[2]),
                          length_text, Percent(ascent), within,
                          std::to_string(unstable) + " of " + std::to_string(o.policies)});
    s.headline[std::string("sweep_") + noise.label + "_unstable"] = static_cast<double>(unstable);
    s.headline[std::string("steps_") + noise.label + "_median_fisher_length"] = length;
    s.headline[std::string("steps_") + noise.label + "_median_deg"] = Degrees(q[1]);
    s.headline[std::string("steps_") + noise.label + "_ascent_share"] = ascent;
  }
  s.tables.push_back(std::move(steps));
  s.text =
      "<p>&gamma; = 0.99, the paper's initial policies (seed " + std::to_string(options.seed) +
      "). The first table spends the whole 10-minute budget on one critic estimate with the "
      "actor frozen: with the paper's noise even that leaves the median initial policy's w "
      "far from the natural gradient, so no step rule can reach 1 % of J* in 10 minutes. The "
      "second table measures NAC as run: its angle test &ang;(w<sub>t+1</sub>, "
      "w<sub>t&minus;&tau;</sub>) &le; &epsilon; passes once the accumulated statistics change "
      "little per transition, which happens after a few hundred transitions at every noise "
      "level, while the critic's error at that point depends on the noise: with any of the "
      "noisy levels the steps are nearly orthogonal to the natural gradient and a large share "
      "climb. The step rule caps each step at Fisher length 0.5 in the all-action estimate "
      "F&#770; of the states visited since the last update; with little transition noise those "
      "states crowd the origin, F&#770; underestimates the F of eq. 18 (whose discounted state "
      "distribution starts from &Sigma;<sub>0</sub>), and the misdirected steps grow long in "
      "the exact metric: this is why the intermediate noise levels end unstable more often "
      "than the paper's (docs/learners.md).</p>";
  return s;
}

}  // namespace natgrad::app::report
