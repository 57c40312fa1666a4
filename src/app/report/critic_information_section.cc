#include "app/report/critic_information_section.h"

#include <cstdio>
#include <string>
#include <vector>

#include "app/experiments/critic_information.h"
#include "natgrad/math/angles.h"

namespace natgrad::app::report {
namespace {

// "paper", "0.1x", "1e-06x": the headline label of a noise scale.
std::string NoiseLabel(double scale) {
  if (scale == 1.0) return "paper";
  char text[32];
  std::snprintf(text, sizeof text, "%gx", scale);
  return text;
}

std::string NoiseName(double scale) {
  if (scale == 1.0) return "the paper's";
  char text[48];
  std::snprintf(text, sizeof text, "%g × the paper's", scale);
  return text;
}

bool Inside(double value, const Interval& interval) {
  return value >= interval.low && value <= interval.high;
}

std::string ShareInterval(const Interval& i) {
  return "[" + Percent(i.low) + ", " + Percent(i.high) + "]";
}

// The verdict's rule, from the optimum test at the paper's noise: limited by information when
// the 95 % interval of the share of ideal steps that stay within 1 % lies below one half and
// holds the resampled prediction; not limited when it lies above one half; otherwise
// inconclusive (the runs cannot tell, or the prediction disagrees with them).
enum class InformationVerdict { kLimited, kNotLimited, kInconclusive };

InformationVerdict Judge(const OptimumStepLevel& paper) {
  if (paper.interval.low >= 0.5) return InformationVerdict::kNotLimited;
  if (paper.interval.high < 0.5 && Inside(paper.resampled_share, paper.interval)) {
    return InformationVerdict::kLimited;
  }
  return InformationVerdict::kInconclusive;
}

CriticInformationOptions Options(const ReportOptions& options) {
  CriticInformationOptions o;
  o.seed = options.seed;
  o.optimum_noise_scales = {1.0, 0.01, 1e-6};
  o.resampling.stream_length = 300000;
  o.resampling.starts = 100;
  if (options.quick) {
    o.checkpoints = {1000, 3000};
    o.streams = 4;
    o.optimum_transitions = 3000;
    o.optimum_runs = 3;
    o.draws = 100;
    o.resampling.stream_length = 10000;
    o.resampling.starts = 10;
  }
  return o;
}

}  // namespace

ReportSection CriticInformationSection(const ReportOptions& options) {
  const CriticInformationOptions o = Options(options);
  const CriticInformation info = RunCriticInformation(o);
  ReportSection s;
  s.id = "nac_information";
  s.title = "NAC's information limit: the critic predicted and measured";

  DataTable data{"critic_prediction", {"transitions"}, {}, 0};
  for (const CriticAngleLevel& level : info.angles) {
    const std::string l = NoiseLabel(level.noise_scale);
    for (const char* column :
         {"_measured_deg", "_low_deg", "_high_deg", "_gaussian_deg", "_resampled_deg"}) {
      data.columns.push_back(l + column);
    }
  }
  HtmlTable angles{{"transition noise", "transitions", "measured median angle (95 % interval)",
                    "resampled prediction", "Gaussian prediction"},
                   {}};
  int points = 0, resampled_inside = 0, gaussian_inside = 0;
  data.rows.assign(o.checkpoints.size(), {});
  for (std::size_t k = 0; k < o.checkpoints.size(); ++k) {
    data.rows[k].push_back(static_cast<double>(o.checkpoints[k]));
  }
  for (const CriticAngleLevel& level : info.angles) {
    for (std::size_t k = 0; k < level.points.size(); ++k) {
      const CriticAnglePoint& p = level.points[k];
      for (const double radians :
           {p.measured, p.interval.low, p.interval.high, p.gaussian, p.resampled}) {
        data.rows[k].push_back(Degrees(radians));
      }
      ++points;
      resampled_inside += Inside(p.resampled, p.interval);
      gaussian_inside += Inside(p.gaussian, p.interval);
      angles.rows.push_back(
          {NoiseName(level.noise_scale), std::to_string(p.transitions),
           DegreesText(p.measured) + " (" + DegreesText(p.interval.low) + ", " +
               DegreesText(p.interval.high) + ")",
           DegreesText(p.resampled) + (Inside(p.resampled, p.interval) ? "" : " (outside)"),
           DegreesText(p.gaussian) + (Inside(p.gaussian, p.interval) ? "" : " (outside)")});
    }
    const CriticAnglePoint& last = level.points.back();
    const std::string key = "angle_" + NoiseLabel(level.noise_scale);
    s.headline[key + "_measured_deg"] = Degrees(last.measured);
    s.headline[key + "_gaussian_deg"] = Degrees(last.gaussian);
    s.headline[key + "_resampled_deg"] = Degrees(last.resampled);
  }
  s.headline["angle_points"] = points;
  s.headline["angle_resampled_inside"] = resampled_inside;
  s.headline["angle_gaussian_inside"] = gaussian_inside;

  std::string plot =
      "set datafile separator ','\nset key outside right\nset logscale x\n"
      "set xlabel 'transitions'\nset ylabel 'median angle (degrees)'\nset xrange [700:50000]\nset "
      "yrange [0:120]\n"
      "plot ";
  for (std::size_t j = 0; j < info.angles.size(); ++j) {
    const std::string title = NoiseLabel(info.angles[j].noise_scale);
    const std::size_t c = 2 + 5 * j;  // the level's measured column, 1-based
    const std::string lc = " lc " + std::to_string(j + 1);
    plot += std::string(j ? ", " : "") +
            "'critic_prediction.csv' skip 1 using 1:" + std::to_string(c) + ":" +
            std::to_string(c + 1) + ":" + std::to_string(c + 2) + " with yerrorbars pt 7" + lc +
            " title '" + title + " measured', '' skip 1 using 1:" + std::to_string(c + 4) +
            " with lines lw 2" + lc + " title '" + title +
            " resampled', '' skip 1 using 1:" + std::to_string(c + 3) + " with lines dt 2" + lc +
            " title '" + title + " Gaussian'";
  }
  s.data.push_back(std::move(data));
  s.figures.push_back(
      {"critic_prediction",
       "LSTD-Q(0)'s w against w* = (1 &minus; &gamma;)F<sup>-1</sup>&nabla;J at the centre "
       "policy, actor frozen (&gamma; = 0.99): the median Fisher-metric angle over " +
           std::to_string(o.streams) +
           " independent streams with its distribution-free 95 % interval (points), the "
           "resampled prediction (solid) and the Gaussian prediction from the sandwich "
           "covariance (dashed), both from other streams.",
       plot + "\n"});
  s.tables.push_back(std::move(angles));

  HtmlTable optimum{{"transition noise", "J(K*, σ)/J* − 1 before the step",
                     "runs within 1 % of J* after the step (95 % interval)", "resampled prediction",
                     "Gaussian prediction"},
                    {}};
  for (const OptimumStepLevel& level : info.optimum) {
    char start[32];
    std::snprintf(start, sizeof start, "%.1e", level.excess_at_start);
    optimum.rows.push_back({NoiseName(level.noise_scale), start,
                            std::to_string(level.within) + " of " + std::to_string(level.runs) +
                                " " + ShareInterval(level.interval),
                            Percent(level.resampled_share), Percent(level.gaussian_share)});
    const std::string key = "optimum_" + NoiseLabel(level.noise_scale);
    s.headline[key + "_within"] = level.within;
    s.headline[key + "_runs"] = level.runs;
    s.headline[key + "_resampled_share"] = level.resampled_share;
    s.headline[key + "_gaussian_share"] = level.gaussian_share;
  }
  s.headline["optimum_transitions"] = static_cast<double>(o.optimum_transitions);
  s.tables.push_back(std::move(optimum));

  const CriticAngleLevel& paper = info.angles.front();
  const OptimumStepLevel& paper_optimum = info.optimum.front();
  const std::string budget = std::to_string(o.checkpoints.back());
  char eta[16];
  std::snprintf(eta, sizeof eta, "%g", o.optimum_eta);
  const InformationVerdict verdict = Judge(paper_optimum);
  s.headline["information_limited"] = verdict == InformationVerdict::kLimited ? 1.0 : 0.0;
  const char* verdict_text =
      verdict == InformationVerdict::kLimited
          ? "With the paper's transition noise NAC is limited by the information in its "
            "10-minute budget, not by its code: "
      : verdict == InformationVerdict::kNotLimited
          ? "With the paper's transition noise the 10-minute budget holds enough information "
            "for an ideal actor, so NAC's misses are its own: "
          : "Inconclusive: these runs cannot tell whether the paper's noise limits NAC by "
            "information, or the prediction disagrees with them: ";
  s.text =
      std::string("<p><b>Verdict.</b> ") + verdict_text + "after " + budget +
      " transitions its critic is " + DegreesText(paper.points.back().measured) +
      " from the natural gradient (median of " + std::to_string(o.streams) +
      " streams; predicted " + DegreesText(paper.points.back().resampled) +
      " from independent streams), and one ideal policy-iteration step from the optimum with "
      "a critic of " +
      std::to_string(o.optimum_transitions) + " transitions stays within 1 % of J* in " +
      std::to_string(paper_optimum.within) + " of " + std::to_string(paper_optimum.runs) +
      " runs (predicted " + Percent(paper_optimum.resampled_share) + "). " +
      std::to_string(resampled_inside) + " of " + std::to_string(points) +
      " resampled predictions and " + std::to_string(gaussian_inside) + " of " +
      std::to_string(points) +
      " Gaussian ones fall inside the measured medians' 95 % intervals (an exact prediction "
      "would miss about 1 in 20). The rule: limited when the 95 % interval of that share lies "
      "below one half and holds the resampled prediction, not limited when it lies above one "
      "half, inconclusive otherwise.</p>"
      "<p>How it is predicted (learners/critic_covariance.h): LSTD-Q(0)'s error is exactly "
      "&theta;&#770; &minus; &theta;* = &Acirc;<sup>-1</sup>&Sigma;&phi;&#770;<sub>t</sub>"
      "&delta;<sub>t</sub>, with &delta;<sub>t</sub> the TD errors of the exact critic "
      "(DiscountedLqReference). The Gaussian prediction uses its asymptotic sandwich "
      "covariance Ā<sup>-1</sup>SĀ<sup>-T</sup>/n; the resampled one sums one "
      "start (the first " +
      std::to_string(o.resampling.start_length) + " transitions from p(x<sub>0</sub>)) and " +
      std::to_string(o.resampling.block_length) + "-transition blocks of a " +
      std::to_string(o.resampling.stream_length) +
      "-transition stream, drawn with replacement, and so keeps the randomness of &Acirc;, "
      "the heavy tails of &delta;&sup2;&phi;&#770;&phi;&#770;<sup>T</sup> and the start's "
      "transient, which the Gaussian misses at small noise. The optimum test starts at the "
      "Riccati gain K* with &eta; = " +
      eta +
      " and takes K' = K &minus; H<sup>-1</sup>E with H = R + &gamma;B<sup>T</sup>PB exact and "
      "E from the critic's w (learners/policy_improvement.h): with the exact w that is policy "
      "iteration, which stays at K*, so every miss is the critic's.</p>";
  return s;
}

}  // namespace natgrad::app::report
