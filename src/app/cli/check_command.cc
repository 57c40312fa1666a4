#include "check_command.h"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "arguments.h"
#include "lq_problem_arguments.h"
#include "natgrad/estimators/episodic_nac.h"
#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/io/json_writer.h"
#include "natgrad/io/mdp_file.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/verify/repeated_verdicts.h"
#include "natgrad/verify/verify_unbiased.h"

namespace natgrad::app::cli {

const char kCheckUsage[] =
    "usage: [mpirun -n K] natgrad check --estimator reinforce|gpomdp|enac --horizon N\n"
    "         [--system FILE.json | --model FILE.json] [--theta v1,...] [--gamma G]\n"
    "         [--baseline none|optimal] [--tolerance D] [--false-failure-rate A]\n"
    "         [--false-pass-rate B] [--batch-sizes M1,M2,...] [--max-episodes E]\n"
    "         [--stopping sequential|fixed] [--control-variates on|off] [--seed S]\n"
    "         [--max-seconds T]\n"
    "         [--repetitions R [--scale-estimate C]] [--json]\n"
    "A verdict (pass, fail or inconclusive, with power) on one of natgrad's estimators on\n"
    "episodes c_0 ... c_N: REINFORCE and GPOMDP (leave-one-out optimal baselines by default)\n"
    "against the exact grad J_N, eNAC's w (Table 2, constant baseline) converging to its exact\n"
    "limit. The problem: an LQ system (the cart-pole by default, or --system; docs/\n"
    "system-file.md) or a finite MDP (--model; docs/mdp-file.md). --tolerance is delta, the\n"
    "bias to detect relative to the target's norm (default 0.05). Exit code 0 pass, 3 fail,\n"
    "4 inconclusive. Under mpirun the batches are spread over the ranks; the report is the\n"
    "same, bit for bit, for any number of ranks (docs/distributed.md). --stopping: sequential\n"
    "(default) looks as the batches come and stops once decided, alpha and beta anytime-valid;\n"
    "fixed draws a pilot's planned size and tests it once (docs/verification.md).\n"
    "--control-variates: on tests the estimate less its regression on statistics of the same\n"
    "episodes whose means are known (the exact advantages weighing the scores, and more;\n"
    "default); off, as it is.\n"
    "--max-seconds T: a wall-clock budget beside --max-episodes: past it the verdict stops,\n"
    "inconclusive where undecided (one process only: the ranks' clocks would disagree).\n"
    "--repetitions R: a calibration run, the verdict at seeds S ... S+R-1, counted, with how\n"
    "likely as many fails are at the stated alpha and as many passes at beta (exit 0; under\n"
    "mpirun the repetitions are spread over the ranks). --scale-estimate C multiplies every\n"
    "estimate by C: a bias of |C - 1| times the target, for the negative control.\n";

namespace {

int ExitCode(verify::Verdict verdict) {
  switch (verdict) {
    case verify::Verdict::kPass: return 0;
    case verify::Verdict::kFail: return 3;
    default: return 4;
  }
}

verify::Problem ReadProblem(const Arguments& arguments) {
  const std::optional<long long> horizon = arguments.Integer("--horizon");
  if (!horizon) throw std::invalid_argument("--horizon: required (see --help)");
  if (*horizon < 0 || *horizon > 1'000'000) {
    throw std::invalid_argument("--horizon: must be an integer in [0, 1000000], got " +
                                std::to_string(*horizon));
  }
  const int N = static_cast<int>(*horizon);
  if (const auto path = arguments.Text("--model")) {
    if (arguments.Has("--system") || arguments.Has("--gamma")) {
      throw std::invalid_argument("--model: give either --model or --system/--gamma, not both");
    }
    const MdpFile file = ReadMdpFile(*path);
    const auto theta = arguments.NumberList("--theta");
    return verify::Problem::EpisodicMdp(file.mdp,
                                        theta ? file.policy.WithTheta(*theta) : file.policy, N);
  }
  const LqProblemArguments lq = ReadLqProblemArguments(arguments);
  return verify::Problem::FiniteHorizonLq(lq.system, lq.Policy(), N);
}

Baseline ReadBaseline(const Arguments& arguments) {
  const std::string name = arguments.Text("--baseline").value_or("optimal");
  if (name == "optimal") return Baseline::kOptimal;
  if (name == "none") return Baseline::kNone;
  throw std::invalid_argument("--baseline: must be none or optimal, got '" + name + "'");
}

verify::Stopping ReadStopping(const Arguments& arguments) {
  const std::string name = arguments.Text("--stopping").value_or("sequential");
  if (name == "sequential") return verify::Stopping::kSequential;
  if (name == "fixed") return verify::Stopping::kFixedSize;
  throw std::invalid_argument("--stopping: must be sequential or fixed, got '" + name + "'");
}

verify::VerdictOptions ReadOptions(const Arguments& arguments, const Job& job) {
  verify::VerdictOptions o;
  o.stopping = ReadStopping(arguments);
  const std::string controls = arguments.Text("--control-variates").value_or("on");
  if (controls != "on" && controls != "off") {
    throw std::invalid_argument("--control-variates: must be on or off, got '" + controls + "'");
  }
  o.control_variates = controls == "on";
  o.relative_tolerance = arguments.Number("--tolerance").value_or(o.relative_tolerance);
  o.false_failure_rate = arguments.Number("--false-failure-rate").value_or(o.false_failure_rate);
  o.false_pass_rate = arguments.Number("--false-pass-rate").value_or(o.false_pass_rate);
  o.max_episodes = arguments.Integer("--max-episodes").value_or(o.max_episodes);
  if (const auto seconds = arguments.Number("--max-seconds")) {
    job.RequireOneProcess("--max-seconds",
                          "a wall-clock budget: the ranks' clocks would disagree on where to stop");
    RequireOptionPositive("--max-seconds", *seconds);
    o.max_seconds = *seconds;
  }
  o.seed = arguments.Seed().value_or(o.seed);
  if (const auto sizes = arguments.IntegerList("--batch-sizes")) {
    o.batch_sizes.clear();
    for (const long long m : *sizes) {
      if (m < 1 || m > 1'000'000) {
        throw std::invalid_argument("--batch-sizes: every size must lie in [1, 1000000], got " +
                                    std::to_string(m));
      }
      o.batch_sizes.push_back(static_cast<int>(m));
    }
  }
  o.work_sharing = job.work_sharing();
  return o;
}

// The report, every number in the shortest form that reads back to the same double: the same
// text for any rank count.
void WriteJson(const verify::VerdictReport& r, const std::string& estimator, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject();
  json.Key("estimator").Value(estimator);
  json.Key("verdict").Value(verify::VerdictName(r.verdict));
  json.Key("reason").Value(r.reason);
  json.Key("statistic").Value(r.statistic);
  json.Key("labels").BeginArray();
  for (const std::string& label : r.labels) json.Value(label);
  json.EndArray();
  json.Key("target").Value(r.target);
  json.Key("tolerance").Value(r.tolerance);
  json.Key("episodes").Value(r.episodes);
  json.Key("seed").Value(r.seed);
  json.Key("stopping").Value(r.stopping == verify::Stopping::kSequential ? "sequential" : "fixed");
  json.Key("control_variates").BeginArray();
  for (const std::string& name : r.control_variates) json.Value(name);
  json.EndArray();
  json.Key("sizes").BeginArray();
  for (const verify::SizeVerdict& v : r.sizes) {
    json.BeginObject();
    json.Key("episodes_per_batch").Value(v.episodes_per_batch);
    json.Key("verdict").Value(verify::VerdictName(v.verdict));
    json.Key("batches").Value(v.batches);
    json.Key("planned_batches").Value(v.planned_batches);
    json.Key("p_value").Value(v.p_value);
    json.Key("false_failure_rate").Value(v.false_failure_rate);
    json.Key("variance_removed").Value(v.controlled ? v.variance_removed : 0.0);
    json.Key("out_of_time").Value(v.out_of_time);
    json.Key("bias_estimate").Value(v.bias_estimate);
    json.Key("bias_least").Value(v.bias_least);
    json.Key("bias_bound").Value(v.bias_bound);
    json.Key("detectable_bias").Value(v.detectable_bias);
    json.Key("mean").Value(v.mean);
    json.Key("z_scores").Value(v.z_scores);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  out << "\n";
}

// The calibration run's counts and tail probabilities, as text or JSON.
void WriteRepeated(const verify::RepeatedVerdicts& r, const verify::VerdictOptions& o,
                   const std::string& estimator, bool json, const Job& job, std::ostream& out) {
  using verify::Verdict;
  const int n = static_cast<int>(r.verdicts.size());
  const double fail_tail = r.UpperTail(Verdict::kFail, o.false_failure_rate);
  const double pass_tail = r.UpperTail(Verdict::kPass, o.false_pass_rate);
  if (!json) {
    const auto line = [&](const char* what, Verdict v, const char* rate_name, double rate,
                          double tail, const char* meaning) {
      out << what << ": " << r.Count(v) << " of " << n << " at a stated rate " << rate_name << " = "
          << FormatNumber(rate) << ": P(as many or more) = " << FormatNumber(tail)
          << " (below 1e-3: " << meaning << ")\n";
    };
    out << estimator << ": " << n << " verdicts at seeds " << r.first_seed << " ... "
        << r.first_seed + n - 1 << " on " << job.size()
        << (job.size() == 1 ? " process: " : " MPI ranks: ") << r.Count(Verdict::kPass) << " pass, "
        << r.Count(Verdict::kFail) << " fail, " << r.Count(Verdict::kInconclusive)
        << " inconclusive\n";
    line("fails", Verdict::kFail, "alpha", o.false_failure_rate, fail_tail,
         "if the estimator is correct, the verdict fails it more often than it states");
    line("passes", Verdict::kPass, "beta", o.false_pass_rate, pass_tail,
         "if the estimator is biased by delta or more, the verdict passes it more often than "
         "it states");
    return;
  }
  JsonWriter w(out);
  w.BeginObject();
  w.Key("estimator").Value(estimator);
  w.Key("repetitions").Value(n);
  w.Key("first_seed").Value(r.first_seed);
  for (const Verdict v : {Verdict::kPass, Verdict::kFail, Verdict::kInconclusive}) {
    w.Key(verify::VerdictName(v)).Value(r.Count(v));
  }
  w.Key("false_failure_rate").Value(o.false_failure_rate);
  w.Key("fail_upper_tail").Value(fail_tail);
  w.Key("false_pass_rate").Value(o.false_pass_rate);
  w.Key("pass_upper_tail").Value(pass_tail);
  for (const Verdict v : {Verdict::kFail, Verdict::kInconclusive}) {
    w.Key(std::string(verify::VerdictName(v)) + "_seeds").BeginArray();
    for (const std::uint64_t seed : r.Seeds(v)) w.Value(seed);
    w.EndArray();
  }
  w.EndObject();
  out << "\n";
}

}  // namespace

int RunCheck(const std::vector<std::string>& args, const Job& job, std::ostream& out) {
  const Arguments arguments(
      args,
      {"--estimator", "--horizon", "--system", "--model", "--theta", "--gamma", "--baseline",
       "--tolerance", "--false-failure-rate", "--false-pass-rate", "--batch-sizes",
       "--max-episodes", "--seed", "--repetitions", "--scale-estimate", "--stopping",
       "--control-variates", "--max-seconds"},
      {"--json"});
  const auto estimator = arguments.Text("--estimator");
  if (!estimator) throw std::invalid_argument("--estimator: required (see --help)");
  if (*estimator != "reinforce" && *estimator != "gpomdp" && *estimator != "enac") {
    throw std::invalid_argument("--estimator: must be reinforce, gpomdp or enac, got '" +
                                *estimator + "'");
  }
  if (*estimator == "enac" && arguments.Has("--baseline")) {
    throw std::invalid_argument("--baseline: applies to reinforce and gpomdp, not to enac");
  }
  const Baseline baseline = ReadBaseline(arguments);
  const verify::Problem problem = ReadProblem(arguments);
  const verify::VerdictOptions options = ReadOptions(arguments, job);
  ValidateAsFlags([&] { options.Validate(problem.targets().gradient.size()); },
                  {{"relative_tolerance", "--tolerance"},
                   {"false_failure_rate", "--false-failure-rate"},
                   {"false_pass_rate", "--false-pass-rate"},
                   {"batch_sizes", "--batch-sizes"},
                   {"max_episodes", "--max-episodes"}});

  const double scale = arguments.Number("--scale-estimate").value_or(1.0);
  if (!(std::isfinite(scale) && scale != 0.0)) {
    throw std::invalid_argument("--scale-estimate: must be finite and nonzero, got " +
                                FormatNumber(scale));
  }
  const std::optional<long long> repetitions = arguments.Integer("--repetitions");
  if (repetitions && (*repetitions < 1 || *repetitions > 1'000'000)) {
    throw std::invalid_argument("--repetitions: must be an integer in [1, 1000000], got " +
                                std::to_string(*repetitions));
  }
  if (arguments.Has("--scale-estimate") && !repetitions) {
    throw std::invalid_argument(
        "--scale-estimate: plants a bias for a calibration run, so it "
        "needs --repetitions");
  }
  const auto check = [&](const verify::VerdictOptions& o) {
    return *estimator == "enac"
               ? verify::VerifyConsistent(
                     [scale](const verify::EpisodeBatch& b) -> Eigen::VectorXd {
                       return scale *
                              EstimateEpisodicNac(b.scored, b.gamma, EnacBaseline::kConstant).w;
                     },
                     problem, problem.targets().episodic_nac_limit, o)
               : verify::VerifyUnbiased(
                     [&, scale](const verify::EpisodeBatch& b) -> Eigen::VectorXd {
                       return scale * (*estimator == "reinforce"
                                           ? EstimateReinforce(b.scored, baseline).gradient
                                           : EstimateGpomdp(b.scored, baseline).gradient);
                     },
                     problem, o);
  };
  if (repetitions) {
    const verify::RepeatedVerdicts repeated = verify::RepeatVerdict(
        [&](std::uint64_t seed) {
          verify::VerdictOptions o = options;
          o.seed = seed;
          o.work_sharing = nullptr;  // whole verdicts on the ranks: each computes its own batches
          return check(o).verdict;
        },
        options.seed, static_cast<int>(*repetitions), job.work_sharing());
    WriteRepeated(repeated, options, *estimator, arguments.Has("--json"), job, out);
    return 0;
  }
  const verify::VerdictReport report = check(options);
  if (arguments.Has("--json")) {
    WriteJson(report, *estimator, out);
  } else {
    out << problem.description() << "\n"
        << *estimator << " on " << job.size() << (job.size() == 1 ? " process\n" : " MPI ranks\n")
        << report.Describe() << "\n";
  }
  // Rank 0 alone reports the verdict, so that the launcher's exit status is its code.
  return job.writes_output() ? ExitCode(report.verdict) : 0;
}

}  // namespace natgrad::app::cli
