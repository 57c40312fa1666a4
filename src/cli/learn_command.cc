#include "learn_command.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "arguments.h"
#include "atomic_file.h"
#include "natgrad/io/json_writer.h"
#include "natgrad/learners/cart_pole_experiment.h"

namespace natgrad::cli {

const char kLearnUsage[] =
    "usage: natgrad learn cartpole --method nac|vanilla|natural|enac|reinforce|gpomdp\n"
    "                              [--seed S] [--policies N] [--gamma G] [--minutes M]\n"
    "                              [--noise-scale S] [--out FILE.csv] [--json]\n"
    "The paper's experiment 4.1: N initial policies (default 100) drawn as in the paper, each\n"
    "improved for M simulated minutes (default 10) by the method; gamma defaults to 0.95.\n"
    "--noise-scale scales the transition noise (1: the paper's, 0: deterministic).\n"
    "--out writes every trace as CSV; --json prints the traces and the summary on stdout.\n"
    "See docs/cli.md and docs/learners.md.\n";

namespace {

std::string Csv(const CartPoleExperiment& e, const std::string& method) {
  std::ostringstream out;
  out.precision(17);
  out << "method,policy,update,samples,minutes,J,K1,K2,K3,K4,eta\n";
  for (std::size_t i = 0; i < e.traces.size(); ++i) {
    for (const TracePoint& p : e.traces[i]) {
      out << method << ',' << i << ',' << p.update << ',' << p.samples << ',' << p.seconds / 60.0
          << ',' << p.J;
      for (Eigen::Index k = 0; k < p.theta.size(); ++k) out << ',' << p.theta(k);
      out << '\n';
    }
  }
  return out.str();
}

void Json(const CartPoleExperiment& e, const CartPoleExperimentOptions& o, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject()
      .Key("method").Value(CartPoleMethodName(o.method))
      .Key("gamma").Value(o.gamma)
      .Key("seed").Value(static_cast<long long>(o.seed))
      .Key("policies").Value(o.policies)
      .Key("minutes").Value(o.minutes)
      .Key("noise_scale").Value(o.noise_scale)
      .Key("J_opt").Value(e.summary.J_opt)
      .Key("summary").BeginObject()
      .Key("fraction_within_1pct_10min").Value(e.summary.fraction_within_1pct_10min)
      .Key("median_minutes_to_1pct");
  if (e.summary.median_minutes_to_1pct) {
    json.Value(*e.summary.median_minutes_to_1pct);
  } else {
    json.Null();
  }
  json.Key("vanilla_step");
  if (o.method == CartPoleMethod::kVanilla) {
    json.Value(e.summary.vanilla_step);
  } else {
    json.Null();
  }
  json.EndObject().Key("traces").BeginArray();
  for (std::size_t i = 0; i < e.traces.size(); ++i) {
    json.BeginObject().Key("policy").Value(static_cast<long long>(i)).Key("points").BeginArray();
    for (const TracePoint& p : e.traces[i]) {
      json.BeginObject()
          .Key("update").Value(p.update)
          .Key("samples").Value(p.samples)
          .Key("minutes").Value(p.seconds / 60.0)
          .Key("J").Value(p.J)
          .Key("theta").Value(p.theta)
          .EndObject();
    }
    json.EndArray().EndObject();
  }
  json.EndArray().EndObject();
}

}  // namespace

void RunLearnCartPole(const std::vector<std::string>& args, std::ostream& out) {
  const Arguments arguments(args, {"--method", "--seed", "--policies", "--gamma", "--minutes", "--noise-scale", "--out"},
                            {"--json"});
  CartPoleExperimentOptions options;
  const auto method = arguments.Text("--method");
  if (!method) throw std::invalid_argument("--method: required (see --help)");
  options.method = ParseCartPoleMethod(*method);
  if (const auto seed = arguments.Integer("--seed")) {
    if (*seed < 0) throw std::invalid_argument("--seed: must be >= 0, got " + std::to_string(*seed));
    options.seed = static_cast<std::uint64_t>(*seed);
  }
  if (const auto policies = arguments.Integer("--policies")) {
    if (*policies < 1 || *policies > 100000) {
      throw std::invalid_argument("--policies: must be in [1, 100000], got " +
                                  std::to_string(*policies));
    }
    options.policies = static_cast<int>(*policies);
  }
  if (const auto gamma = arguments.Number("--gamma")) {
    if (!(*gamma > 0.0 && *gamma < 1.0)) {
      throw std::invalid_argument("--gamma: must lie in (0, 1) for the cart-pole experiment, got " +
                                  arguments.Text("--gamma").value());
    }
    options.gamma = *gamma;
  }
  if (const auto minutes = arguments.Number("--minutes")) {
    if (!(*minutes > 0.0 && *minutes <= 10000.0)) {
      throw std::invalid_argument("--minutes: must lie in (0, 10000], got " +
                                  arguments.Text("--minutes").value());
    }
    options.minutes = *minutes;
  }
  if (const auto noise = arguments.Number("--noise-scale")) options.noise_scale = *noise;
  const CartPoleExperiment experiment = RunCartPoleExperiment(options);
  if (const auto path = arguments.Text("--out")) {
    WriteFileAtomically(*path, Csv(experiment, *method));
  }
  if (arguments.Has("--json")) {
    Json(experiment, options, out);
    return;
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "method %s, gamma %g, %d policies, %g simulated minutes each\n"
                "J* = %.6g; within 1%% of J* by 10 minutes: %.1f%%; median minutes to 1%%: ",
                method->c_str(), options.gamma, options.policies, options.minutes,
                experiment.summary.J_opt, 100.0 * experiment.summary.fraction_within_1pct_10min);
  out << line;
  if (experiment.summary.median_minutes_to_1pct) {
    out << *experiment.summary.median_minutes_to_1pct << "\n";
  } else {
    out << "not reached\n";
  }
  if (options.method == CartPoleMethod::kVanilla) {
    out << "vanilla step size (best of the grid): " << experiment.summary.vanilla_step << "\n";
  }
}

}  // namespace natgrad::cli
