#include "app/experiments/cart_pole_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/random/uniform_real_distribution.hpp>

#include "app/experiments/parallel_for.h"
#include "natgrad/learners/summary_bytes.h"
#include "natgrad/learners/true_gradient_learner.h"
#include "natgrad/math/option_checks.h"
#include "natgrad/math/quantiles.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"

namespace natgrad::app {
namespace {

constexpr double kWithin = 1.01;         // "within 1 % of the optimum"
constexpr double kReportMinutes = 10.0;  // the paper's ten minutes
constexpr double kSecondsPerStep = kCartPoleTimeStep;

struct MethodName {
  CartPoleMethod method;
  const char* name;
};
constexpr MethodName kMethodNames[] = {{CartPoleMethod::kNac, "nac"},
                                       {CartPoleMethod::kVanilla, "vanilla"},
                                       {CartPoleMethod::kNatural, "natural"},
                                       {CartPoleMethod::kEnac, "enac"},
                                       {CartPoleMethod::kReinforce, "reinforce"},
                                       {CartPoleMethod::kGpomdp, "gpomdp"}};

double Median(const std::vector<double>& values) { return Quantile(values, 0.5); }

// A policy's J for an order statistic: one whose J does not exist ranks above every other.
double CostOrInfinity(const TracePoint& p) {
  return p.J.value_or(std::numeric_limits<double>::infinity());
}

std::optional<double> IfFinite(double v) {
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

// The sample counts of a trace's updates (without the initial point).
std::vector<long long> UpdateSamples(const Trace& trace) {
  std::vector<long long> samples;
  for (std::size_t k = 1; k < trace.size(); ++k) samples.push_back(trace[k].samples);
  return samples;
}

// Update times every `interval` transitions up to `minutes`.
std::vector<long long> Schedule(long long interval, double minutes) {
  std::vector<long long> samples;
  const long long total = std::llround(minutes * 60.0 / kSecondsPerStep);
  for (long long s = interval; s <= total; s += interval) samples.push_back(s);
  return samples;
}

// run(i) for every policy i: in parallel on this process's threads, or shared out by
// `sharing` and brought back bit for bit.
template <typename Run>
std::vector<LearnerSummary> ForEachPolicy(int count, const WorkSharing* sharing, const Run& run) {
  std::vector<LearnerSummary> runs(count);
  if (sharing == nullptr) {
    ParallelFor(count, [&](int i) { runs[i] = run(i); });
    return runs;
  }
  const std::vector<std::string> bytes = sharing->All(
      0, count, "policy", [&](long long i) { return SummaryBytes(run(static_cast<int>(i))); },
      WorkSharing::Threads::kThreads);
  for (int i = 0; i < count; ++i) runs[i] = SummaryFromBytes(bytes[i]);
  return runs;
}

// Minutes to 1 % (∞ if never) of each run.
std::vector<double> MinutesToOptimum(const std::vector<LearnerSummary>& runs, double J_opt) {
  std::vector<double> minutes;
  for (const LearnerSummary& run : runs) {
    minutes.push_back(MinutesToReach(run.trace, kWithin * J_opt)
                          .value_or(std::numeric_limits<double>::infinity()));
  }
  return minutes;
}

}  // namespace

std::optional<CartPoleMethod> FindCartPoleMethod(const std::string& name) {
  for (const MethodName& m : kMethodNames) {
    if (name == m.name) return m.method;
  }
  return std::nullopt;
}

std::string CartPoleMethodNames() {
  std::string names;
  for (const MethodName& m : kMethodNames) {
    if (!names.empty()) names += ", ";
    names += m.name;
  }
  return names;
}

std::string CartPoleMethodName(CartPoleMethod method) {
  for (const MethodName& m : kMethodNames) {
    if (method == m.method) return m.name;
  }
  return "unknown";
}

std::vector<GaussianLinearPolicy> DrawPaperInitialPolicies(const LinearQuadraticSystem& system,
                                                           int count, std::uint64_t seed) {
  if (count < 1) {
    throw std::invalid_argument("the number of initial policies must be >= 1, got " +
                                std::to_string(count));
  }
  const Eigen::RowVector4d centre(10, 15, -90, -25);
  std::vector<GaussianLinearPolicy> policies;
  RandomEngine engine = RandomStream(seed, 0xC0FFEE);  // the draw's own stream
  boost::random::uniform_real_distribution<double> unit(-1.0, 1.0);
  // About 3.3 % of the paper's draws are stable on the cart-pole at γ = 0.95 and 1.0 % at
  // γ = 0.99: 10⁶ + 1 000 per policy draws fail to find enough with probability below e⁻⁹⁰⁰⁰
  // at either, whatever the count; only a system with (almost) no stable draws exhausts them.
  const long long max_draws = 1'000'000 + 1'000LL * count;
  for (long long draw = 0; static_cast<int>(policies.size()) < count; ++draw) {
    if (draw == max_draws) {
      throw std::invalid_argument("only " + std::to_string(policies.size()) + " of " +
                                  std::to_string(count) +
                                  " initial policies are stable (finite J) in " +
                                  std::to_string(max_draws) + " draws from the paper's ranges");
    }
    Eigen::RowVector4d K;
    for (int j = 0; j < 4; ++j) K(j) = centre(j) + 400.0 * unit(engine);
    const double sigma = 0.5 + 0.4 * unit(engine);
    const double s = sigma - kPaperSigmaMin;  // = 1/(1 + exp(η))
    const GaussianLinearPolicy policy(K, Eigen::VectorXd::Constant(1, std::log(1.0 / s - 1.0)),
                                      kPaperSigmaMin);
    if (DiscountedCostExists(system, policy)) policies.push_back(policy);
  }
  return policies;
}

ConvergenceSummary Summarise(const std::vector<LearnerSummary>& runs, double J_opt) {
  if (runs.empty()) throw std::invalid_argument("Summarise needs at least one run");
  const std::vector<double> minutes = MinutesToOptimum(runs, J_opt);
  ConvergenceSummary s;
  const auto within =
      std::count_if(minutes.begin(), minutes.end(), [](double m) { return m <= kReportMinutes; });
  s.fraction_within_1pct_10min = static_cast<double>(within) / static_cast<double>(minutes.size());
  s.q25_minutes_to_1pct = IfFinite(Quantile(minutes, 0.25));
  s.median_minutes_to_1pct = IfFinite(Quantile(minutes, 0.5));
  s.q75_minutes_to_1pct = IfFinite(Quantile(minutes, 0.75));
  return s;
}

std::optional<double> MinutesToReach(const Trace& trace, double target) {
  for (const TracePoint& p : trace) {
    if (p.J && *p.J <= target) return p.seconds / 60.0;
  }
  return std::nullopt;
}

void CartPoleExperimentOptions::Validate() const {
  RequireOptionIn("gamma", gamma, 0.0, 1.0, Bounds::kOpen);
  RequireOptionIn("noise_scale", noise_scale, 0.0, kMaxNoiseScale);
  RequireOptionAtLeast("policies", policies, 1);
  RequireOptionPositive("minutes", minutes);
  RequireOptionAtLeast("update_interval", update_interval, 1);
  const NacOptions nac_default;
  const EpisodicOptions episodic_default;
  const auto set_by_experiment = [&](bool changed, const std::string& field,
                                     const std::string& source) {
    if (changed) {
      throw std::invalid_argument(field + ": set by the experiment from " + source +
                                  "; leave its default");
    }
  };
  set_by_experiment(nac.max_transitions != nac_default.max_transitions, "nac.max_transitions",
                    "minutes");
  set_by_experiment(nac.seconds_per_transition != nac_default.seconds_per_transition,
                    "nac.seconds_per_transition", "the cart-pole's 60 Hz");
  set_by_experiment(episodic.updates != episodic_default.updates, "episodic.updates", "minutes");
  set_by_experiment(episodic.seconds_per_step != episodic_default.seconds_per_step,
                    "episodic.seconds_per_step", "the cart-pole's 60 Hz");
  set_by_experiment(!(episodic.step == episodic_default.step), "episodic.step",
                    "nac.step (eNAC) or likelihood_ratio_step (REINFORCE, GPOMDP)");
  ValidateMember("nac", [&] { nac.Validate(); });
  ValidateMember("episodic", [&] { episodic.Validate(); });
  ValidateMember("natural_step", [&] { natural_step.Validate(); });
  ValidateMember("likelihood_ratio_step", [&] { likelihood_ratio_step.Validate(); });
  if (vanilla_grid.empty()) throw std::invalid_argument("vanilla_grid: must not be empty");
  for (std::size_t i = 0; i < vanilla_grid.size(); ++i) {
    RequireOptionPositive("vanilla_grid[" + std::to_string(i) + "]", vanilla_grid[i]);
  }
  RequireOptionPositive("paired_vanilla_step", paired_vanilla_step);
}

CartPoleExperiment RunCartPoleExperiment(const CartPoleExperimentOptions& o) {
  o.Validate();
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(o.gamma, o.noise_scale);
  const reference::RiccatiSolution optimum = reference::SolveDiscountedRiccati(system);
  CartPoleExperiment result;
  result.summary.J_opt =
      reference::DiscountedCost(system, optimum.K, Eigen::VectorXd::Constant(1, kPaperSigmaMin));
  result.initial = DrawPaperInitialPolicies(system, o.policies, o.seed);
  const auto& initial = result.initial;
  const long long transitions = std::llround(o.minutes * 60.0 / kSecondsPerStep);
  const std::vector<long long> update_samples = Schedule(o.update_interval, o.minutes);

  switch (o.method) {
    case CartPoleMethod::kNac: {
      NacOptions nac = o.nac;
      nac.max_transitions = transitions;
      nac.seconds_per_transition = kSecondsPerStep;
      result.runs = ForEachPolicy(o.policies, o.work_sharing, [&](int i) {
        return RunNac(system, initial[i], CartPoleAcceptableRegion{}, nac,
                      RandomSeed{o.seed, static_cast<std::uint64_t>(i)});
      });
      if (o.paired_baselines) {
        const StepRule vanilla{StepRule::Kind::kFixed, o.paired_vanilla_step, 1.0, 0.0};
        const auto paired = [&](TrueGradient kind, const StepRule& step) {
          return ForEachPolicy(o.policies, o.work_sharing, [&](int i) {
            return RunTrueGradient(system, initial[i], kind, step,
                                   UpdateSamples(result.runs[i].trace), kSecondsPerStep);
          });
        };
        result.paired_vanilla = paired(TrueGradient::kVanilla, vanilla);
        result.paired_natural = paired(TrueGradient::kNatural, o.natural_step);
        result.paired_vanilla_summary = Summarise(result.paired_vanilla, result.summary.J_opt);
        result.paired_natural_summary = Summarise(result.paired_natural, result.summary.J_opt);
      }
      break;
    }
    case CartPoleMethod::kNatural:
      result.runs = ForEachPolicy(o.policies, o.work_sharing, [&](int i) {
        return RunTrueGradient(system, initial[i], TrueGradient::kNatural, o.natural_step,
                               update_samples, kSecondsPerStep);
      });
      break;
    case CartPoleMethod::kVanilla: {
      double best_minutes = std::numeric_limits<double>::infinity();
      double best_final = best_minutes;
      for (double alpha : o.vanilla_grid) {
        const StepRule step{StepRule::Kind::kFixed, alpha, 1.0};
        std::vector<LearnerSummary> runs = ForEachPolicy(o.policies, o.work_sharing, [&](int i) {
          return RunTrueGradient(system, initial[i], TrueGradient::kVanilla, step, update_samples,
                                 kSecondsPerStep);
        });
        std::vector<double> finals;
        for (const LearnerSummary& run : runs) finals.push_back(CostOrInfinity(run.trace.back()));
        const double minutes = Median(MinutesToOptimum(runs, result.summary.J_opt));
        const double final_J = Median(finals);
        // The first α is kept until a better one comes (a comparison with ∞ or NaN is false).
        if (result.runs.empty() || minutes < best_minutes ||
            (minutes == best_minutes && final_J < best_final)) {
          best_minutes = minutes;
          best_final = final_J;
          result.runs = std::move(runs);
          result.summary.vanilla_step = alpha;
        }
      }
      break;
    }
    case CartPoleMethod::kEnac:
    case CartPoleMethod::kReinforce:
    case CartPoleMethod::kGpomdp: {
      EpisodicOptions episodic = o.episodic;
      const long long per_update =
          static_cast<long long>(episodic.horizon + 1) * episodic.episodes_per_update;
      episodic.updates = static_cast<int>(transitions / per_update);
      episodic.seconds_per_step = kSecondsPerStep;
      episodic.step = o.method == CartPoleMethod::kEnac ? o.nac.step : o.likelihood_ratio_step;
      const EpisodicMethod method = o.method == CartPoleMethod::kEnac ? EpisodicMethod::kEnac
                                    : o.method == CartPoleMethod::kReinforce
                                        ? EpisodicMethod::kReinforce
                                        : EpisodicMethod::kGpomdp;
      result.runs = ForEachPolicy(o.policies, o.work_sharing, [&](int i) {
        return RunEpisodic(system, initial[i], method, episodic,
                           RandomSeed{o.seed, static_cast<std::uint64_t>(i)});
      });
      break;
    }
  }

  static_cast<ConvergenceSummary&>(result.summary) = Summarise(result.runs, result.summary.J_opt);
  return result;
}

}  // namespace natgrad::app
