#include "learn_arm_command.h"

#include <cstdio>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/experiments/arm_reaching.h"
#include "arguments.h"
#include "atomic_file.h"
#include "natgrad/io/json_writer.h"
#include "natgrad/math/angles.h"

namespace natgrad::app::cli {

const char kLearnArmUsage[] =
    "usage: natgrad learn arm --method enac|reinforce [--seed S] [--target x,y,z]\n"
    "                         [--runs R] [--trials T] [--step STEP] [--cost per-sample|integral]\n"
    "                         [--out FILE.csv] [--json]\n"
    "The paper's experiment 4.2: the hand target (m, shoulder frame: x forward, y left, z up;\n"
    "default 0.4,-0.1,-0.2) becomes joint goals by inverse kinematics; one movement primitive\n"
    "per joint learns the reaching task from zero weights over R runs (default 1) of T trials\n"
    "(default 400); run 0's movement is executed on the MuJoCo arm. --step is eNAC's kappa\n"
    "(default 120) or REINFORCE's alpha (default 30). --cost chooses the velocity sum\n"
    "(default per-sample, as the paper prints it). --out writes the cost traces as CSV.\n"
    "See docs/cli.md and docs/dmp.md.\n";

namespace {

ArmReachingOptions ParseOptions(const Arguments& arguments) {
  ArmReachingOptions o;
  const auto method = arguments.Text("--method");
  if (!method) throw std::invalid_argument("--method: required (see --help)");
  if (*method == "enac") {
    o.method = EpisodicMethod::kEnac;
  } else if (*method == "reinforce") {
    o.method = EpisodicMethod::kReinforce;
    o.learning.step = 30.0;
  } else {
    throw std::invalid_argument("--method: must be enac or reinforce, got " + *method);
  }
  if (const auto seed = arguments.Seed()) o.seed = *seed;
  if (const auto runs = arguments.Integer("--runs")) {
    if (*runs < 1 || *runs > 1000) {
      throw std::invalid_argument("--runs: must be in [1, 1000], got " + std::to_string(*runs));
    }
    o.runs = static_cast<int>(*runs);
  }
  if (const auto trials = arguments.Integer("--trials")) {
    if (*trials < o.learning.episodes_per_update || *trials > 1000000) {
      throw std::invalid_argument(
          "--trials: must be in [" + std::to_string(o.learning.episodes_per_update) +
          ", 1000000] (one update takes that many), got " + std::to_string(*trials));
    }
    o.learning.trials = static_cast<int>(*trials);
  }
  if (const auto step = arguments.Number("--step")) o.learning.step = *step;
  if (const auto cost = arguments.Text("--cost")) {
    if (*cost != "per-sample" && *cost != "integral") {
      throw std::invalid_argument("--cost: must be per-sample or integral, got " + *cost);
    }
    o.velocity_per_sample = *cost == "per-sample";
  }
  ValidateAsFlags([&] { o.Validate(); }, {{"learning.step", "--step"}});
  return o;
}

std::string Csv(const ArmReachingResult& r, const std::string& method) {
  std::ostringstream out;
  out.precision(17);
  out << "method,run,trials,cost\n";
  for (std::size_t run = 0; run < r.experiment.runs.size(); ++run) {
    for (const ReachingTracePoint& p : r.experiment.runs[run].trace) {
      out << method << ',' << run << ',' << p.trials << ',' << p.cost << '\n';
    }
  }
  return out.str();
}

void Tracking(JsonWriter& json, const TrackingReport& t) {
  const Eigen::Index last = t.hand_path.rows() - 1;
  json.BeginObject()
      .Key("max_abs_error_rad")
      .Value(t.max_abs_error)
      .Key("rms_error_rad")
      .Value(t.rms_error)
      .Key("max_abs_torque_Nm")
      .Value(t.max_abs_torque)
      .Key("saturated_steps")
      .Value(static_cast<long long>(t.saturated_steps))
      .Key("hand_end_m")
      .Value(Eigen::VectorXd(t.hand_path.row(last).transpose()))
      .EndObject();
}

void OptionalTrials(JsonWriter& json, const std::optional<int>& v) {
  if (v) {
    json.Value(static_cast<long long>(*v));
  } else {
    json.Null();
  }
}

void Json(const ArmReachingResult& r, const ArmReachingOptions& o, const std::string& method,
          std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject()
      .Key("method")
      .Value(method)
      .Key("seed")
      .Value(o.seed)
      .Key("runs")
      .Value(static_cast<long long>(o.runs))
      .Key("trials")
      .Value(static_cast<long long>(o.learning.trials))
      .Key("step")
      .Value(o.learning.step)
      .Key("cost")
      .Value(o.velocity_per_sample ? "per-sample" : "integral")
      .Key("target_m")
      .Value(Eigen::VectorXd(r.target))
      .Key("start_rad")
      .Value(r.start)
      .Key("goal_rad")
      .Value(r.goal)
      .Key("ik_error_m")
      .Value(r.ik_error)
      .Key("initial_cost")
      .Value(r.experiment.initial_cost)
      .Key("optimal_cost")
      .Value(r.experiment.optimal_cost)
      .Key("median_trials_to_low_cost");
  OptionalTrials(json, r.experiment.median_trials_to_low_cost);
  json.Key("median_trials_to_converged");
  OptionalTrials(json, r.experiment.median_trials_to_converged);
  json.Key("initial_tracking");
  Tracking(json, r.initial_tracking);
  json.Key("learned_tracking");
  Tracking(json, r.learned_tracking);
  json.Key("traces").BeginArray();
  for (const ReachingRun& run : r.experiment.runs) {
    json.BeginArray();
    for (const ReachingTracePoint& p : run.trace) {
      json.BeginArray().Value(static_cast<long long>(p.trials)).Value(p.cost).EndArray();
    }
    json.EndArray();
  }
  json.EndArray().EndObject();
}

std::string Trials(const std::optional<int>& v) {
  return v ? std::to_string(*v) : std::string("not reached");
}

}  // namespace

void RunLearnArm(const std::vector<std::string>& args, std::ostream& out) {
  const Arguments arguments(
      args, {"--method", "--seed", "--target", "--runs", "--trials", "--step", "--cost", "--out"},
      {"--json"});
  const ArmReachingOptions options = ParseOptions(arguments);
  Eigen::Vector3d target(0.4, -0.1, -0.2);
  if (const auto list = arguments.NumberList("--target")) {
    if (list->size() != 3) {
      throw std::invalid_argument("--target: needs x,y,z (3 numbers), got " +
                                  std::to_string(list->size()));
    }
    target = *list;
  }
  const HumanoidArm arm;
  const ArmReachingResult r = LearnArmReach(arm, target, options);
  const std::string method = *arguments.Text("--method");
  if (const auto path = arguments.Text("--out")) WriteFileAtomically(*path, Csv(r, method));
  if (arguments.Has("--json")) {
    Json(r, options, method, out);
    return;
  }
  const TrackingReport& t = r.learned_tracking;
  const Eigen::Vector3d hand = t.hand_path.bottomRows(1).transpose();
  char line[512];
  std::snprintf(line, sizeof line,
                "method %s, %d run(s) of %d trials, %s cost; target (%.3f, %.3f, %.3f) m\n"
                "cost: initial %.6g, optimum %.6g, run 0 final %.6g\n"
                "median trials to low cost (90%% of the improvement): %s; to converged (99%%): %s\n"
                "executed on the arm: max tracking error %.3g mrad, %d saturated steps; hand ends "
                "%.3f m from the target\n",
                method.c_str(), options.runs, options.learning.trials,
                options.velocity_per_sample ? "per-sample" : "integral", target(0), target(1),
                target(2), r.experiment.initial_cost, r.experiment.optimal_cost,
                r.experiment.runs.front().trace.back().cost,
                Trials(r.experiment.median_trials_to_low_cost).c_str(),
                Trials(r.experiment.median_trials_to_converged).c_str(), 1e3 * t.max_abs_error,
                t.saturated_steps, (hand - target).norm());
  out << line << "joint goals (deg):";
  for (int j = 0; j < kArmJoints; ++j) {
    out << ' ' << HumanoidArm::JointNames()[j] << ' ' << Degrees(r.goal(j));
  }
  out << "\n";
}

}  // namespace natgrad::app::cli
