#include "natgrad/verify/sampler_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/reference/lq_step_moments.h"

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

void RequireEpisode(const Episode& e, int horizon, Eigen::Index n, RandomSeed first,
                    std::size_t index) {
  const auto where = [&] {
    return "the sampler's episode " + std::to_string(index) + " of the batch at stream " +
           std::to_string(first.stream);
  };
  if (e.costs.size() != static_cast<std::size_t>(horizon) + 1 ||
      e.states.size() < static_cast<std::size_t>(horizon) + 1) {
    throw std::invalid_argument(where() + " must have N + 1 = " + std::to_string(horizon + 1) +
                                " costs and at least as many states, got " +
                                std::to_string(e.costs.size()) + " and " +
                                std::to_string(e.states.size()));
  }
  for (const Eigen::VectorXd& x : e.states) {
    if (x.size() != n) {
      throw std::invalid_argument(where() + ": a state has " + std::to_string(x.size()) +
                                  " entries, the system " + std::to_string(n));
    }
  }
}

}  // namespace

std::vector<int> DefaultCheckedSteps(int horizon, Eigen::Index state_dim) {
  const Eigen::Index per_step = state_dim + state_dim * (state_dim + 1) / 2 + 1;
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

VerdictReport VerifyLqSampler(const EpisodeDraw& draw, const LinearQuadraticSystem& system,
                              const AnyGaussianLinearPolicy& policy, int horizon,
                              const VerdictOptions& options, std::vector<int> steps) {
  const std::vector<reference::StepMoments> exact =
      reference::LqStepMoments(system, reference::LqPolicyCoordinates(policy), horizon);
  if (steps.empty()) steps = DefaultCheckedSteps(horizon, system.state_dim());
  RequireSteps(steps, horizon);
  const Eigen::Index n = system.state_dim();

  std::vector<Moment> moments;
  std::vector<double> target, scale;
  std::vector<std::string> labels;
  const auto add = [&](Moment m, double value, double s, std::string label) {
    moments.push_back(m);
    target.push_back(value);
    scale.push_back(s);
    labels.push_back(std::move(label));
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

  VerdictOptions o = options;
  if (o.batch_sizes.empty()) o.batch_sizes = {10};
  const auto d = static_cast<Eigen::Index>(target.size());
  o.absolute_tolerance = o.relative_tolerance * Eigen::Map<const Eigen::VectorXd>(scale.data(), d);
  const BatchDraw statistic = [&](RandomSeed first, int count) {
    const std::vector<Episode> episodes = draw(first, count);
    if (episodes.size() != static_cast<std::size_t>(count)) {
      throw std::invalid_argument("the sampler must return " + std::to_string(count) +
                                  " episodes, got " + std::to_string(episodes.size()));
    }
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(d);
    for (std::size_t e = 0; e < episodes.size(); ++e) {
      RequireEpisode(episodes[e], horizon, n, first, e);
      for (Eigen::Index k = 0; k < d; ++k) {
        const Moment& m = moments[static_cast<std::size_t>(k)];
        const Eigen::VectorXd& x = episodes[e].states[static_cast<std::size_t>(m.step)];
        sum(k) += m.i < 0   ? episodes[e].costs[static_cast<std::size_t>(m.step)]
                  : m.j < 0 ? x(m.i)
                            : x(m.i) * x(m.j);
      }
    }
    return Eigen::VectorXd(sum / static_cast<double>(count));
  };
  return VerifyMean(statistic, Eigen::Map<const Eigen::VectorXd>(target.data(), d),
                    std::move(labels), o);
}

}  // namespace natgrad::verify
