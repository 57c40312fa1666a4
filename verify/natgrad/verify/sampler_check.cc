#include "natgrad/verify/sampler_check.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/reference/lq_step_moments.h"
#include "natgrad/reference/mdp_step_distributions.h"

namespace natgrad::verify {
namespace {

// A coordinate whose exact variance is below this share of its second moment is fixed (a
// fixed start state): its moments are constants, checked through the later steps they
// drive, not as entries of their own (a constant entry gives a test nothing to see).
constexpr double kFixedCoordinate = 1e-12;

// One tested moment: which step and coordinates (j < 0: a mean; i < 0: the cost).
struct Moment {
  int step;
  Eigen::Index i, j;
};

std::string StateLabel(int t, Eigen::Index i) {
  return "x_" + std::to_string(t) + "[" + std::to_string(i) + "]";
}

void RequireSteps(const std::vector<int>& steps, int horizon) {
  std::vector<int> sorted = steps;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    if (sorted[k] < 0 || sorted[k] > horizon) {
      throw std::invalid_argument("checked step " + std::to_string(sorted[k]) +
                                  " must lie in [0, " + std::to_string(horizon) + "]");
    }
    if (k > 0 && sorted[k] == sorted[k - 1]) {
      throw std::invalid_argument("checked step " + std::to_string(sorted[k]) + " is given twice");
    }
  }
}

// Where an episode is, for messages: "the sampler's episode 3 of the batch at stream 40".
std::string EpisodeName(RandomSeed first, std::size_t index) {
  return "the sampler's episode " + std::to_string(index) + " of the batch at stream " +
         std::to_string(first.stream);
}

// N + 1 costs and at least N + 1 states, each of which `state_rule` accepts (else it names
// the rule the state broke); or, where `terminal` is given, T ≤ N costs and T + 1 states, the
// last one terminal (an episode that ended early).
void RequireEpisode(const Episode& e, int horizon, RandomSeed first, std::size_t index,
                    const std::function<std::string(const Eigen::VectorXd&)>& state_rule,
                    const std::function<bool(const Eigen::VectorXd&)>& terminal = {}) {
  const std::size_t T = e.costs.size(), full = static_cast<std::size_t>(horizon) + 1;
  const bool complete = T == full && e.states.size() >= full;
  const bool ended = terminal && T < full && e.states.size() == T + 1;
  if (!complete && !ended) {
    throw std::invalid_argument(
        EpisodeName(first, index) + " must have N + 1 = " + std::to_string(full) +
        " costs and at least as many states" +
        (terminal ? ", or T <= N costs and T + 1 states ending at a terminal state" : "") +
        ", got " + std::to_string(T) + " and " + std::to_string(e.states.size()));
  }
  for (const Eigen::VectorXd& x : e.states) {
    const std::string broken = state_rule(x);
    if (!broken.empty()) throw std::invalid_argument(EpisodeName(first, index) + ": " + broken);
  }
  if (ended && !terminal(e.states.back())) {
    throw std::invalid_argument(EpisodeName(first, index) + " has " + std::to_string(T) +
                                " costs, fewer than N + 1 = " + std::to_string(full) +
                                ", but ends at state " + FormatNumber(e.states.back()(0)) +
                                ", which is not terminal");
  }
}

// The tested entries: exact means, the scales their tolerance is δ of, labels.
struct Entries {
  std::vector<double> target, scale;
  std::vector<std::string> labels;
  void Add(double value, double s, std::string label) {
    target.push_back(value);
    scale.push_back(s);
    labels.push_back(std::move(label));
  }
};

// The batch sizes where the options give none: a batch's moments are plain means, so one size
// sees every bias.
const std::vector<int> kDefaultBatchSizes = {10};

// VerifyMean of the batch means of `accumulate(episode, sum)` (which adds one episode's
// statistics to sum) against the entries, each to within δ times its scale; an episode is
// first checked by `check(episode, first, index)`.
VerdictReport VerifyEpisodeMeans(
    const EpisodeDraw& draw, Entries entries, const VerdictOptions& options,
    const std::function<void(const Episode&, RandomSeed, std::size_t)>& check,
    const std::function<void(const Episode&, Eigen::VectorXd&)>& accumulate) {
  VerdictOptions o = options;
  if (o.batch_sizes.empty()) o.batch_sizes = kDefaultBatchSizes;
  const auto d = static_cast<Eigen::Index>(entries.target.size());
  o.absolute_tolerance =
      o.relative_tolerance * Eigen::Map<const Eigen::VectorXd>(entries.scale.data(), d);
  const BatchDraw statistic = [&](RandomSeed first, int count) {
    const std::vector<Episode> episodes = draw(first, count);
    if (episodes.size() != static_cast<std::size_t>(count)) {
      throw std::invalid_argument("the sampler must return " + std::to_string(count) +
                                  " episodes, got " + std::to_string(episodes.size()));
    }
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(d);
    for (std::size_t e = 0; e < episodes.size(); ++e) {
      check(episodes[e], first, e);
      accumulate(episodes[e], sum);
    }
    return Eigen::VectorXd(sum / static_cast<double>(count));
  };
  return VerifyMean(statistic, Eigen::Map<const Eigen::VectorXd>(entries.target.data(), d),
                    std::move(entries.labels), o);
}

// 0 … N if `per_step` entries a step fit kMostCheckedEntries that often, else 0, 1, 2, 4, 8,
// … and N, as many as fit (at least 0 and N).
std::vector<int> CheckedSteps(int horizon, Eigen::Index per_step) {
  const auto fit =
      static_cast<std::size_t>(std::max<Eigen::Index>(2, kMostCheckedEntries / per_step));
  std::vector<int> steps;
  if (static_cast<std::size_t>(horizon) + 1 <= fit) {
    for (int t = 0; t <= horizon; ++t) steps.push_back(t);
    return steps;
  }
  steps.push_back(0);
  for (int t = 1; t < horizon && steps.size() + 1 < fit; t *= 2) steps.push_back(t);
  steps.push_back(horizon);
  return steps;
}

}  // namespace

std::vector<int> DefaultCheckedSteps(int horizon, Eigen::Index state_dim) {
  return CheckedSteps(horizon, state_dim + state_dim * (state_dim + 1) / 2 + 1);
}

std::vector<int> DefaultMdpCheckedSteps(int horizon, Eigen::Index states) {
  return CheckedSteps(horizon,
                      std::min(states, kMostStatesPerStep) + (states > kMostStatesPerStep) + 1);
}

VerdictReport VerifyLqSampler(const EpisodeDraw& draw, const LinearQuadraticSystem& system,
                              const AnyGaussianLinearPolicy& policy, int horizon,
                              const VerdictOptions& options, std::vector<int> steps) {
  const std::vector<reference::StepMoments> exact =
      reference::LqStepMoments(system, reference::LqPolicyCoordinates(policy), horizon);
  if (steps.empty()) steps = DefaultCheckedSteps(horizon, system.state_dim());
  RequireSteps(steps, horizon);
  const Eigen::Index n = system.state_dim();

  std::vector<Moment> moments;
  Entries entries;
  const auto add = [&](Moment m, double value, double s, std::string label) {
    moments.push_back(m);
    entries.Add(value, s, std::move(label));
  };
  for (int t : steps) {
    const reference::StepMoments& m = exact[static_cast<std::size_t>(t)];
    const Eigen::VectorXd rms = m.second_moment.diagonal().cwiseMax(0.0).cwiseSqrt();
    const auto fixed = [&](Eigen::Index i) {
      return m.second_moment(i, i) - m.mean(i) * m.mean(i) <=
             kFixedCoordinate * m.second_moment(i, i);
    };
    for (Eigen::Index i = 0; i < n; ++i) {
      if (!fixed(i)) add({t, i, -1}, m.mean(i), rms(i), "E[" + StateLabel(t, i) + "]");
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = i; j < n; ++j) {
        if (fixed(i) || fixed(j)) continue;
        add({t, i, j}, m.second_moment(i, j), rms(i) * rms(j),
            "E[" + StateLabel(t, i) + " " + StateLabel(t, j) + "]");
      }
    }
    add({t, -1, -1}, m.expected_cost, m.expected_cost, "E[c_" + std::to_string(t) + "]");
  }
  const auto check = [&](const Episode& e, RandomSeed first, std::size_t index) {
    RequireEpisode(e, horizon, first, index, [n](const Eigen::VectorXd& x) {
      return x.size() == n ? std::string()
                           : "a state has " + std::to_string(x.size()) + " entries, the system " +
                                 std::to_string(n);
    });
  };
  return VerifyEpisodeMeans(
      draw, std::move(entries), options, check, [&](const Episode& e, Eigen::VectorXd& sum) {
        for (std::size_t k = 0; k < moments.size(); ++k) {
          const Moment& m = moments[k];
          const Eigen::VectorXd& x = e.states[static_cast<std::size_t>(m.step)];
          sum(static_cast<Eigen::Index>(k)) += m.i < 0   ? e.costs[static_cast<std::size_t>(m.step)]
                                               : m.j < 0 ? x(m.i)
                                                         : x(m.i) * x(m.j);
        }
      });
}

VerdictReport VerifyMdpSampler(const EpisodeDraw& draw, const FiniteMdp& mdp,
                               const MdpPolicy& policy, int horizon, const VerdictOptions& options,
                               std::vector<int> steps) {
  const std::vector<reference::StepDistribution> exact =
      reference::MdpStepDistributions(mdp, policy, horizon);
  const Eigen::Index S = mdp.state_count();
  if (steps.empty()) steps = DefaultMdpCheckedSteps(horizon, S);
  RequireSteps(steps, horizon);
  // E_π[c(s, a)²] per state, for the cost's root mean square.
  Eigen::VectorXd squared_cost(S);
  for (Eigen::Index s = 0; s < S; ++s) {
    squared_cost(s) = policy.Probabilities(s).dot(mdp.costs().row(s).cwiseAbs2().transpose());
  }
  const double largest_cost = std::max(mdp.costs().cwiseAbs().maxCoeff(), 1.0);

  // A frequency is tested only where the pilot is all but sure to see it vary: with
  // probability p in [least, 1 − least] an entry is the same in all n·M pilot episodes with
  // probability below e^(−20) (else it would count as a constant off its target: a fail).
  const std::vector<int>& sizes =
      options.batch_sizes.empty() ? kDefaultBatchSizes : options.batch_sizes;
  const int smallest = *std::min_element(sizes.begin(), sizes.end());
  const double least = 20.0 / (static_cast<double>(options.pilot_batches) * smallest);
  const auto testable = [least](double p) { return p >= least && p <= 1.0 - least; };

  // Per checked step, each state's entry: its own for the listed states, else the others'
  // (−1: not counted, the likeliest state's among them).
  struct Step {
    int t;
    std::vector<Eigen::Index> entry;
    Eigen::Index cost = 0;
  };
  std::vector<Step> checked;
  Entries entries;
  const auto next = [&] { return static_cast<Eigen::Index>(entries.target.size()); };
  const double floor = 1.0 / static_cast<double>(S);
  for (int t : steps) {
    const Eigen::VectorXd& p = exact[static_cast<std::size_t>(t)].state;
    std::vector<Eigen::Index> order;
    for (Eigen::Index s = 0; s < S; ++s) {
      if (testable(p(s))) order.push_back(s);
    }
    const auto listed = std::min(order.size(), static_cast<std::size_t>(kMostStatesPerStep));
    std::partial_sort(
        order.begin(), order.begin() + static_cast<std::ptrdiff_t>(listed), order.end(),
        [&p](Eigen::Index a, Eigen::Index b) { return p(a) > p(b) || (p(a) == p(b) && a < b); });
    order.resize(listed);
    double rest = 1.0;
    for (const Eigen::Index s : order) rest -= p(s);
    // Frequencies that sum to 1 in every episode would be a relation tying the smallest one's
    // tolerance to all the others': the likeliest state's is left implied (1 − their sum).
    const Eigen::Index implied = order.empty() ? -1 : order.front();
    if (!order.empty()) order.erase(order.begin());
    std::sort(order.begin(), order.end());
    Step step{.t = t, .entry = std::vector<Eigen::Index>(static_cast<std::size_t>(S), -1)};
    for (const Eigen::Index s : order) {
      step.entry[static_cast<std::size_t>(s)] = next();
      entries.Add(p(s), std::max(p(s), floor),
                  "Pr[s_" + std::to_string(t) + " = " + std::to_string(s) + "]");
    }
    rest = std::max(rest, 0.0);
    if (testable(rest)) {
      for (Eigen::Index s = 0; s < S; ++s) {
        if (step.entry[static_cast<std::size_t>(s)] < 0 && s != implied) {
          step.entry[static_cast<std::size_t>(s)] = next();
        }
      }
      entries.Add(rest, std::max(rest, floor), "Pr[s_" + std::to_string(t) + " other]");
    }
    step.cost = next();
    const double rms = std::sqrt(p.dot(squared_cost));
    entries.Add(exact[static_cast<std::size_t>(t)].expected_cost, rms > 0.0 ? rms : largest_cost,
                "E[c_" + std::to_string(t) + "]");
    checked.push_back(std::move(step));
  }
  const auto check = [&](const Episode& e, RandomSeed first, std::size_t index) {
    RequireEpisode(
        e, horizon, first, index,
        [S](const Eigen::VectorXd& x) {
          const bool index_state = x.size() == 1 && x(0) >= 0.0 && x(0) < static_cast<double>(S) &&
                                   x(0) == std::floor(x(0));
          return index_state ? std::string()
                             : "a state must be one index in [0, " + std::to_string(S - 1) +
                                   "] (a 1-vector), got " + FormatMatrix(x.transpose());
        },
        [&mdp](const Eigen::VectorXd& x) { return mdp.terminal(static_cast<Eigen::Index>(x(0))); });
  };
  // An episode that ended at s_T stays there at no cost (the absorbing chain the exact step
  // distributions describe).
  return VerifyEpisodeMeans(
      draw, std::move(entries), options, check, [&](const Episode& e, Eigen::VectorXd& sum) {
        for (const Step& step : checked) {
          const auto t = static_cast<std::size_t>(step.t);
          const bool running = t < e.costs.size();
          const Eigen::VectorXd& state = running ? e.states[t] : e.states.back();
          const Eigen::Index entry = step.entry[static_cast<std::size_t>(state(0))];
          if (entry >= 0) sum(entry) += 1.0;
          if (running) sum(step.cost) += e.costs[t];
        }
      });
}

}  // namespace natgrad::verify
