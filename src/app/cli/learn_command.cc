#include "learn_command.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "app/experiments/cart_pole_experiment.h"
#include "arguments.h"
#include "atomic_file.h"
#include "natgrad/io/json_writer.h"

namespace natgrad::app::cli {

const char kLearnUsage[] =
    "usage: natgrad learn cartpole --method nac|vanilla|natural|enac|reinforce|gpomdp\n"
    "                              [--seed S] [--policies N] [--gamma G] [--minutes M]\n"
    "                              [--noise-scale S] [--paired] [--episodes E]\n"
    "                              [--start-state-baseline] [--out FILE.csv] [--json]\n"
    "The paper's experiment 4.1: N initial policies (default 100) drawn as in the paper, each\n"
    "improved for M simulated minutes (default 10) by the method; gamma defaults to 0.95.\n"
    "--noise-scale scales the transition noise (1: the paper's, 0: deterministic).\n"
    "--paired (with nac) also runs the true vanilla and natural gradients at NAC's update times.\n"
    "--episodes (enac, reinforce, gpomdp): 1 s episodes per update (default 5).\n"
    "--start-state-baseline (enac): regress the returns on the start state's quadratic\n"
    "features instead of a constant (needs episodes, or forgetting, beyond 16 unknowns).\n"
    "--out writes every trace as CSV; --json prints the traces and the summary on stdout.\n"
    "See docs/cli.md and docs/learners.md.\n";

namespace {

std::string Csv(const CartPoleExperiment& e, const std::string& method) {
  std::ostringstream out;
  out.precision(17);
  out << "method,policy,update,samples,minutes,J,K1,K2,K3,K4,eta\n";
  for (std::size_t i = 0; i < e.runs.size(); ++i) {
    for (const TracePoint& p : e.runs[i].trace) {
      out << method << ',' << i << ',' << p.update << ',' << p.samples << ',' << p.seconds / 60.0
          << ',';
      if (p.J) {
        out << *p.J;
      } else {
        out << "inf";
      }
      for (Eigen::Index k = 0; k < p.theta.size(); ++k) out << ',' << p.theta(k);
      out << '\n';
    }
  }
  return out.str();
}

void OptionalValue(JsonWriter& json, const std::optional<double>& v) {
  if (v) {
    json.Value(*v);
  } else {
    json.Null();
  }
}

void WriteSummary(JsonWriter& json, const ConvergenceSummary& s) {
  json.Key("fraction_within_1pct_10min").Value(s.fraction_within_1pct_10min);
  json.Key("median_minutes_to_1pct");
  OptionalValue(json, s.median_minutes_to_1pct);
  json.Key("quartiles_minutes_to_1pct").BeginArray();
  OptionalValue(json, s.q25_minutes_to_1pct);
  OptionalValue(json, s.q75_minutes_to_1pct);
  json.EndArray();
}

void WriteTraces(JsonWriter& json, const std::vector<LearnerSummary>& runs) {
  json.BeginArray();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    json.BeginObject()
        .Key("policy")
        .Value(static_cast<long long>(i))
        .Key("termination")
        .Value(runs[i].completed() ? "completed" : "unstable")
        .Key("message")
        .Value(runs[i].message)
        .Key("points")
        .BeginArray();
    for (const TracePoint& p : runs[i].trace) {
      json.BeginObject()
          .Key("update")
          .Value(p.update)
          .Key("samples")
          .Value(p.samples)
          .Key("minutes")
          .Value(p.seconds / 60.0)
          .Key("J");
      OptionalValue(json, p.J);
      json.Key("theta").Value(p.theta).EndObject();
    }
    json.EndArray().EndObject();
  }
  json.EndArray();
}

void Json(const CartPoleExperiment& e, const CartPoleExperimentOptions& o, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject()
      .Key("method")
      .Value(CartPoleMethodName(o.method))
      .Key("gamma")
      .Value(o.gamma)
      .Key("seed")
      .Value(o.seed)
      .Key("policies")
      .Value(o.policies)
      .Key("minutes")
      .Value(o.minutes)
      .Key("noise_scale")
      .Value(o.noise_scale)
      .Key("J_opt")
      .Value(e.summary.J_opt)
      .Key("summary")
      .BeginObject();
  WriteSummary(json, e.summary);
  json.Key("vanilla_step");
  OptionalValue(json, o.method == CartPoleMethod::kVanilla
                          ? std::optional<double>(e.summary.vanilla_step)
                          : std::nullopt);
  json.EndObject().Key("traces");
  WriteTraces(json, e.runs);
  json.Key("paired");
  if (e.paired_vanilla.empty()) {
    json.Null();
  } else {
    json.BeginObject().Key("vanilla_step").Value(o.paired_vanilla_step);
    json.Key("vanilla").BeginObject().Key("summary").BeginObject();
    WriteSummary(json, e.paired_vanilla_summary);
    json.EndObject().Key("traces");
    WriteTraces(json, e.paired_vanilla);
    json.EndObject().Key("natural").BeginObject().Key("summary").BeginObject();
    WriteSummary(json, e.paired_natural_summary);
    json.EndObject().Key("traces");
    WriteTraces(json, e.paired_natural);
    json.EndObject().EndObject();
  }
  json.EndObject();
}

// "within 1 % by 10 minutes: …; minutes to 1 %: median … (quartiles …, …)".
std::string Describe(const ConvergenceSummary& s) {
  const auto text = [](const std::optional<double>& v) {
    char buffer[32];
    if (!v) return std::string("not reached");
    std::snprintf(buffer, sizeof buffer, "%.3g", *v);
    return std::string(buffer);
  };
  char line[256];
  std::snprintf(line, sizeof line,
                "within 1%% of J* by 10 minutes: %.1f%%; minutes to 1%%: "
                "median %s (quartiles %s, %s)",
                100.0 * s.fraction_within_1pct_10min, text(s.median_minutes_to_1pct).c_str(),
                text(s.q25_minutes_to_1pct).c_str(), text(s.q75_minutes_to_1pct).c_str());
  return line;
}

}  // namespace

void RunLearnCartPole(const std::vector<std::string>& args, const Job& job, std::ostream& out) {
  const Arguments arguments(args,
                            {"--method", "--seed", "--policies", "--gamma", "--minutes",
                             "--noise-scale", "--episodes", "--out"},
                            {"--json", "--paired", "--start-state-baseline"});
  CartPoleExperimentOptions options;
  const auto method = arguments.Text("--method");
  if (!method) throw std::invalid_argument("--method: required (see --help)");
  const std::optional<CartPoleMethod> found = FindCartPoleMethod(*method);
  if (!found) {
    throw std::invalid_argument("--method: must be one of " + CartPoleMethodNames() + "; got '" +
                                *method + "'");
  }
  options.method = *found;
  if (const auto seed = arguments.Seed()) options.seed = *seed;
  if (const auto policies = arguments.Integer("--policies")) {
    if (*policies < 1 || *policies > 100000) {
      throw std::invalid_argument("--policies: must be in [1, 100000], got " +
                                  std::to_string(*policies));
    }
    options.policies = static_cast<int>(*policies);
  }
  if (const auto gamma = arguments.Number("--gamma")) options.gamma = *gamma;
  if (const auto minutes = arguments.Number("--minutes")) {
    if (!(*minutes > 0.0 && *minutes <= 10000.0)) {
      throw std::invalid_argument("--minutes: must lie in (0, 10000], got " +
                                  arguments.Text("--minutes").value());
    }
    options.minutes = *minutes;
  }
  if (const auto noise = arguments.Number("--noise-scale")) options.noise_scale = *noise;
  if (arguments.Has("--paired")) {
    if (options.method != CartPoleMethod::kNac) {
      throw std::invalid_argument(
          "--paired: pairs the true gradients with NAC's update times, "
          "so it needs --method nac, got --method " +
          *method);
    }
    options.paired_baselines = true;
  }
  const bool episodic = options.method == CartPoleMethod::kEnac ||
                        options.method == CartPoleMethod::kReinforce ||
                        options.method == CartPoleMethod::kGpomdp;
  if (const auto episodes = arguments.Integer("--episodes")) {
    if (!episodic || *episodes < 2 || *episodes > 100000) {
      throw std::invalid_argument(
          "--episodes: needs --method enac, reinforce or gpomdp and a "
          "count in [2, 100000], got " +
          arguments.Text("--episodes").value() + " with --method " + *method);
    }
    options.episodic.episodes_per_update = static_cast<int>(*episodes);
  }
  if (arguments.Has("--start-state-baseline")) {
    if (options.method != CartPoleMethod::kEnac) {
      throw std::invalid_argument(
          "--start-state-baseline: eNAC's baseline, so it needs --method "
          "enac, got --method " +
          *method);
    }
    options.episodic.enac_baseline = EnacBaseline::kStartState;
  }
  ValidateAsFlags([&] { options.Validate(); },
                  {{"gamma", "--gamma"}, {"noise_scale", "--noise-scale"}});
  options.work_sharing = job.work_sharing();
  const CartPoleExperiment experiment = RunCartPoleExperiment(options);
  if (const auto path = arguments.Text("--out"); path && job.writes_output()) {
    WriteFileAtomically(*path, Csv(experiment, *method));
  }
  if (arguments.Has("--json")) {
    Json(experiment, options, out);
    return;
  }
  char line[256];
  std::snprintf(line, sizeof line, "method %s, gamma %g, %d policies, %g simulated minutes each\n",
                method->c_str(), options.gamma, options.policies, options.minutes);
  out << line << "J* = " << experiment.summary.J_opt << "; " << Describe(experiment.summary)
      << "\n";
  if (options.method == CartPoleMethod::kVanilla) {
    out << "vanilla step size (best of the grid): " << experiment.summary.vanilla_step << "\n";
  }
  if (!experiment.paired_vanilla.empty()) {
    out << "true vanilla gradient at NAC's update times (step " << options.paired_vanilla_step
        << "): " << Describe(experiment.paired_vanilla_summary) << "\n"
        << "true natural gradient at NAC's update times: "
        << Describe(experiment.paired_natural_summary) << "\n";
  }
}

}  // namespace natgrad::app::cli
