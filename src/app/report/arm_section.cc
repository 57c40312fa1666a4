#include "app/report/arm_section.h"

#include <algorithm>
#include <cstdio>

#include "app/experiments/arm_reaching.h"

namespace natgrad::app::report {
namespace {

const Eigen::Vector3d kTarget(0.4, -0.1, -0.2);

// Per update, the quartiles of the cost over the runs (all runs share the update times).
void AddCostQuartiles(DataTable& table, const ReachingExperiment& e, std::size_t column) {
  const std::size_t points = e.runs.front().trace.size();
  if (table.rows.size() < points) table.rows.resize(points, std::vector<double>(7, NAN));
  for (std::size_t i = 0; i < points; ++i) {
    std::vector<double> cost;
    for (const ReachingRun& run : e.runs) {
      cost.push_back(i < run.trace.size() ? run.trace[i].cost
                                          : std::numeric_limits<double>::infinity());
    }
    const std::array<double, 3> q = Quartiles(std::move(cost));
    table.rows[i][0] = e.runs.front().trace[i].trials;
    for (int k = 0; k < 3; ++k) table.rows[i][column + k] = q[k];
  }
}

DataTable Joints(const std::string& name, const ArmTrajectory& t) {
  DataTable table{name, {"seconds"}, {}, 0};
  for (const std::string& joint : HumanoidArm::JointNames()) table.columns.push_back(joint);
  for (Eigen::Index k = 0; k < t.position.rows(); ++k) {
    std::vector<double> row{k * t.dt};
    for (int j = 0; j < kArmJoints; ++j) row.push_back(t.position(k, j));
    table.rows.push_back(row);
  }
  return table;
}

DataTable Hand(const std::string& name, const TrackingReport& r) {
  DataTable table{name, {"x", "y", "z"}, {}, 0};
  for (Eigen::Index k = 0; k < r.hand_path.rows(); ++k) {
    table.rows.push_back({r.hand_path(k, 0), r.hand_path(k, 1), r.hand_path(k, 2)});
  }
  return table;
}

std::string TrialsText(const std::optional<int>& t, int budget) {
  return t ? std::to_string(*t) : "not reached in " + std::to_string(budget);
}

}  // namespace

ReportSection ArmSection(const ReportOptions& options) {
  const HumanoidArm arm;
  ArmReachingOptions enac;
  enac.seed = options.seed;
  enac.runs = options.quick ? 3 : 10;
  enac.learning.trials = options.quick ? 150 : 1500;
  ArmReachingOptions reinforce = enac;
  reinforce.method = EpisodicMethod::kReinforce;
  reinforce.learning.step = 30.0;
  const ArmReachingResult a = LearnArmReach(arm, kTarget, enac);
  const ArmReachingResult b = LearnArmReach(arm, kTarget, reinforce);

  ReportSection s;
  s.id = "arm";
  s.title = "Figure 3(a): motor primitives on the humanoid arm, eNAC against REINFORCE";
  DataTable cost{"fig3a_cost",
                 {"trials", "enac_q25", "enac_median", "enac_q75", "reinforce_q25",
                  "reinforce_median", "reinforce_q75"},
                 {},
                 0};
  AddCostQuartiles(cost, a.experiment, 1);
  AddCostQuartiles(cost, b.experiment, 4);
  s.data.push_back(std::move(cost));
  s.data.push_back(Joints("fig3a_initial_joints", a.initial));
  s.data.push_back(Joints("fig3a_learned_joints", a.learned));
  s.data.push_back(Hand("fig3a_initial_hand", a.initial_tracking));
  s.data.push_back(Hand("fig3a_learned_hand", a.learned_tracking));
  s.data.push_back({"fig3a_target", {"x", "y", "z"}, {{kTarget(0), kTarget(1), kTarget(2)}}, 0});

  char optimum[64];
  std::snprintf(optimum, sizeof optimum, "%.6g", a.experiment.optimal_cost);
  const std::string common = "set datafile separator ','\nset key outside right\n";
  s.figures.push_back(
      {"fig3a_cost",
       "Figure 3(a): the cost of the seven-DOF reach against trials (from the first update), "
       "median and interquartile "
       "band over " +
           std::to_string(enac.runs) + " seeds; grey: the closed-form optimum C*.",
       common + "set logscale x\nset logscale y\nset xrange [" +
           std::to_string(enac.learning.episodes_per_update) + ":" +
           std::to_string(enac.learning.trials) +
           "]\nset xlabel 'trials'\nset ylabel 'cost'\n"
           "set style fill transparent solid 0.2 noborder\nplot "
           "'fig3a_cost.csv' skip 1 every ::1 using 1:2:4 with filledcurves lc 1 notitle, "
           "'' skip 1 every ::1 using 1:3 with lines lw 2 lc 1 title 'eNAC', "
           "'' skip 1 every ::1 using 1:5:7 with filledcurves lc 2 notitle, "
           "'' skip 1 every ::1 using 1:6 with lines lw 2 lc 2 title 'REINFORCE', " +
           std::string(optimum) + " with lines dt 3 lc rgb 'gray' title 'C*'\n"});
  // Each joint titled by name (`skip 1` drops the header row that columnheader would read).
  std::string joints = common + "set xlabel 'seconds'\nset ylabel 'joint angle (rad)'\nplot ";
  for (int j = 0; j < kArmJoints; ++j) {
    const std::string column = std::to_string(j + 2), colour = std::to_string(j + 1);
    joints += "'fig3a_learned_joints.csv' skip 1 using 1:" + column + " with lines lw 2 lc " +
              colour + " title '" + HumanoidArm::JointNames()[j] +
              "', 'fig3a_initial_joints.csv' skip 1 using 1:" + column + " with lines dt 2 lc " +
              colour + " notitle" + (j + 1 < kArmJoints ? ", " : "\n");
  }
  s.figures.push_back(
      {"fig3a_joints",
       "The joint trajectories of seed 0: zero weights (dashed) and learned by eNAC (solid).",
       joints});
  s.figures.push_back(
      {"fig3a_hand",
       "The hand's path as executed in MuJoCo (metres, shoulder frame), zero weights and "
       "learned, and the target.",
       common + "set xlabel 'x'\nset ylabel 'y'\nset zlabel 'z'\nset view 60,30\nsplot "
                "'fig3a_initial_hand.csv' skip 1 using 1:2:3 with lines dt 2 lw 2 "
                "title 'zero weights', "
                "'fig3a_learned_hand.csv' skip 1 using 1:2:3 with lines lw 2 title 'eNAC', "
                "'fig3a_target.csv' skip 1 using 1:2:3 with points pt 7 ps 2 title 'target'\n"});

  const Eigen::Index last = a.learned_tracking.hand_path.rows() - 1;
  const double miss = (a.learned_tracking.hand_path.row(last).transpose() - kTarget).norm();
  char text[1024];
  std::snprintf(
      text, sizeof text,
      "<p>Seven joints, one movement primitive each (10 weights, &tau; = 0.5 s, dt = 5 ms, "
      "stepped exactly for a forcing term held over each step), the paper's "
      "reaching cost with its velocity sum over samples; low cost = 90 %% of the possible "
      "improvement, converged = 99 %%. eNAC: low cost after %s trials, converged after %s "
      "(medians of %d seeds). REINFORCE (&alpha; = 30): low cost %s. The learned movement is "
      "tracked within %.2f mrad; its hand ends %.3f m from the target, because the printed "
      "cost's optimum stops short (docs/dmp.md).</p>",
      TrialsText(a.experiment.median_trials_to_low_cost, enac.learning.trials).c_str(),
      TrialsText(a.experiment.median_trials_to_converged, enac.learning.trials).c_str(), enac.runs,
      TrialsText(b.experiment.median_trials_to_low_cost, reinforce.learning.trials).c_str(),
      1e3 * a.learned_tracking.max_abs_error, miss);
  s.text = text;
  if (a.experiment.median_trials_to_low_cost) {
    s.headline["enac_trials_to_low_cost"] = *a.experiment.median_trials_to_low_cost;
  }
  if (a.experiment.median_trials_to_converged) {
    s.headline["enac_trials_to_converged"] = *a.experiment.median_trials_to_converged;
  }
  if (b.experiment.median_trials_to_low_cost) {
    s.headline["reinforce_trials_to_low_cost"] = *b.experiment.median_trials_to_low_cost;
  }
  s.headline["reinforce_trials"] = reinforce.learning.trials;
  s.headline["runs"] = enac.runs;
  s.headline["tracking_error_rad"] = a.learned_tracking.max_abs_error;
  s.headline["hand_miss_m"] = miss;
  return s;
}

}  // namespace natgrad::app::report
