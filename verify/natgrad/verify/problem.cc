#include "natgrad/verify/problem.h"

#include <memory>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_horizon_lq_advantages.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/mdp_sampler.h"

namespace natgrad::verify {
namespace {

// "<family>, N = 5" or "<family>, infinite horizon (episodes truncated at N = 5)"; refuses N < 0.
std::string Description(const char* family, int horizon, bool truncated) {
  if (horizon < 0) {
    std::string rule = "horizon: must be >= 0, got ";
    throw std::invalid_argument(rule += std::to_string(horizon));
  }
  std::string text = family;
  text += truncated ? ", infinite horizon (episodes truncated at N = " : ", N = ";
  text += std::to_string(horizon);
  if (truncated) text += ")";
  return text;
}

// A solve that needs a regular Fisher matrix; empty where that matrix is singular, so that a
// problem whose ∇J exists can still be built (a check against the empty target says why).
template <class Solve>
Eigen::VectorXd IfRegular(const Solve& solve) {
  try {
    return solve();
  } catch (const std::invalid_argument&) {
    return {};
  }
}

template <class Policy>
Problem::Sampler LqSampler(const LinearQuadraticSystem& system, const Policy& policy, int horizon) {
  auto shared = std::make_shared<const Policy>(policy);
  const EpisodeSampler sampler(system, policy);
  const double gamma = system.gamma();
  return [shared, sampler, gamma, horizon](RandomSeed first, int count) {
    EpisodeBatch batch;
    batch.gamma = gamma;
    if constexpr (std::is_same_v<Policy, GaussianLinearPolicy>) {
      batch.policy = shared;
    } else {
      batch.parameterised_policy = shared;
    }
    for (int e = 0; e < count; ++e) {
      RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
      batch.episodes.push_back(sampler.Sample(horizon, engine));
      batch.scored.push_back(ScoreEpisode(batch.episodes.back(), *shared, gamma));
    }
    return batch;
  };
}

void RequirePolicy(const std::shared_ptr<const MdpPolicy>& policy) {
  if (!policy) throw std::invalid_argument("a finite-MDP problem needs a policy, got null");
}

// MdpSampler's episodes, scored and as paths.
Problem::Sampler MdpEpisodeSampler(const FiniteMdp& mdp, std::shared_ptr<const MdpPolicy> policy,
                                   int horizon) {
  auto shared = std::make_shared<const FiniteMdp>(mdp);
  return [shared, policy = std::move(policy), horizon](RandomSeed first, int count) {
    const MdpSampler sampler(*shared, *policy);
    const double gamma = shared->gamma();
    EpisodeBatch batch;
    batch.gamma = gamma;
    for (int e = 0; e < count; ++e) {
      RandomEngine engine = first.Offset(static_cast<std::uint64_t>(e)).Engine();
      batch.episodes.emplace_back();
      batch.scored.push_back(sampler.SampleEpisode(horizon, gamma, engine, &batch.episodes.back()));
    }
    return batch;
  };
}

}  // namespace

Problem::Problem(std::string description, std::vector<std::string> labels, ProblemTargets targets,
                 Sampler sampler, Advantages advantages)
    : description_(std::move(description)),
      labels_(std::move(labels)),
      targets_(std::move(targets)),
      sampler_(std::move(sampler)),
      advantages_(std::move(advantages)) {
  const Eigen::Index d = targets_.gradient.size();
  const auto fits = [d](Eigen::Index size) { return size == 0 || size == d; };
  if (d < 1 || static_cast<Eigen::Index>(labels_.size()) != d ||
      !fits(targets_.natural_gradient.size()) || !fits(targets_.episodic_nac_limit.size()) ||
      !fits(targets_.truncation_bias.size()) ||
      !(targets_.fisher.size() == 0 ||
        (targets_.fisher.rows() == d && targets_.fisher.cols() == d))) {
    throw std::invalid_argument(
        "Problem: the gradient (" + std::to_string(d) + " entries), the labels (" +
        std::to_string(labels_.size()) +
        ") and every other target must have one entry per parameter (>= 1)");
  }
  if (targets_.truncation_bias.size() == 0) targets_.truncation_bias = Eigen::VectorXd::Zero(d);
  if (!sampler_) throw std::invalid_argument("Problem: the sampler is empty");
}

namespace {

// γ^t A_t(x_t, u_t), t = 0 … N, of an episode, from A_t(x, u) = advantage(t, x, u).
template <class StepAdvantage>
Problem::Advantages Discounted(double gamma, StepAdvantage advantage) {
  return [gamma, advantage = std::move(advantage)](const Episode& episode) {
    Eigen::VectorXd a(static_cast<Eigen::Index>(episode.actions.size()));
    double discount = 1.0;
    for (Eigen::Index t = 0; t < a.size(); ++t, discount *= gamma) {
      const auto k = static_cast<std::size_t>(t);
      a(t) = discount * advantage(static_cast<int>(t), episode.states[k], episode.actions[k]);
    }
    return a;
  };
}

// The LQ families' advantages; none where the tables would not fit.
template <class Policy>
Problem::Advantages LqAdvantages(const LinearQuadraticSystem& system, const Policy& policy,
                                 int horizon) {
  using reference::FiniteHorizonLqAdvantages;
  if (!FiniteHorizonLqAdvantages::Fits(system, horizon)) return {};
  auto table = std::make_shared<const FiniteHorizonLqAdvantages>(system, policy, horizon);
  return Discounted(system.gamma(),
                    [table](int t, const Eigen::VectorXd& x, const Eigen::VectorXd& u) {
                      return (*table)(t, x, u);
                    });
}

// A finite MDP's, each state and action index a 1-vector of the episode.
Problem::Advantages MdpAdvantages(std::shared_ptr<const reference::EpisodicMdpReference> ref,
                                  double gamma) {
  return Discounted(
      gamma, [ref = std::move(ref)](int t, const Eigen::VectorXd& s, const Eigen::VectorXd& a) {
        return ref->Advantages(t)(static_cast<Eigen::Index>(s(0)), static_cast<Eigen::Index>(a(0)));
      });
}

// The LQ families for either form of the policy.
template <class Policy>
Problem FiniteHorizonLqProblem(const LinearQuadraticSystem& system, const Policy& policy,
                               int horizon, std::vector<std::string> labels) {
  const reference::FiniteHorizonLqReference ref(system, policy, horizon);
  return Problem(Description("LQ system", horizon, false), std::move(labels),
                 {.gradient = ref.Gradient(),
                  .fisher = ref.Fisher(),
                  .natural_gradient = IfRegular([&] { return ref.NaturalGradient(); }),
                  .episodic_nac_limit = IfRegular([&] { return ref.EpisodicNacLimit(); }),
                  .truncation_bias = {}},
                 LqSampler(system, policy, horizon), LqAdvantages(system, policy, horizon));
}

template <class Policy>
Problem DiscountedLqProblem(const LinearQuadraticSystem& system, const Policy& policy, int horizon,
                            std::vector<std::string> labels) {
  const reference::DiscountedLqReference infinite(system, policy);
  const reference::FiniteHorizonLqReference finite(system, policy, horizon);
  return Problem(Description("LQ system", horizon, true), std::move(labels),
                 {.gradient = infinite.Gradient(),
                  .fisher = infinite.Fisher(),
                  .natural_gradient = IfRegular([&] { return infinite.NaturalGradient(); }),
                  .episodic_nac_limit = IfRegular([&] { return finite.EpisodicNacLimit(); }),
                  .truncation_bias = finite.Gradient() - infinite.Gradient()},
                 LqSampler(system, policy, horizon), LqAdvantages(system, policy, horizon));
}

}  // namespace

Problem Problem::FiniteHorizonLq(const LinearQuadraticSystem& system,
                                 const GaussianLinearPolicy& policy, int horizon) {
  return FiniteHorizonLqProblem(system, policy, horizon, ThetaLabels(policy));
}

Problem Problem::DiscountedLq(const LinearQuadraticSystem& system,
                              const GaussianLinearPolicy& policy, int horizon) {
  return DiscountedLqProblem(system, policy, horizon, ThetaLabels(policy));
}

Problem Problem::FiniteHorizonLq(const LinearQuadraticSystem& system,
                                 const ParameterisedGaussianPolicy& policy, int horizon) {
  return FiniteHorizonLqProblem(system, policy, horizon,
                                IndexLabels("theta", policy.ParameterCount()));
}

Problem Problem::DiscountedLq(const LinearQuadraticSystem& system,
                              const ParameterisedGaussianPolicy& policy, int horizon) {
  return DiscountedLqProblem(system, policy, horizon,
                             IndexLabels("theta", policy.ParameterCount()));
}

Problem Problem::EpisodicMdp(const FiniteMdp& mdp, const GibbsPolicy& policy, int horizon) {
  return EpisodicMdp(mdp, std::make_shared<const GibbsPolicy>(policy), horizon);
}

Problem Problem::DiscountedMdp(const FiniteMdp& mdp, const GibbsPolicy& policy, int horizon) {
  return DiscountedMdp(mdp, std::make_shared<const GibbsPolicy>(policy), horizon);
}

Problem Problem::EpisodicMdp(const FiniteMdp& mdp, std::shared_ptr<const MdpPolicy> policy,
                             int horizon) {
  RequirePolicy(policy);
  auto ref = std::make_shared<const reference::EpisodicMdpReference>(mdp, *policy, horizon);
  return Problem(Description("finite MDP", horizon, false),
                 IndexLabels("theta", policy->ParameterCount()),
                 {.gradient = ref->Gradient(),
                  .fisher = ref->Fisher(),
                  .natural_gradient = IfRegular([&] { return ref->NaturalGradient(); }),
                  .episodic_nac_limit = IfRegular([&] { return ref->EpisodicNacLimit(); }),
                  .truncation_bias = {}},
                 MdpEpisodeSampler(mdp, policy, horizon), MdpAdvantages(ref, mdp.gamma()));
}

Problem Problem::DiscountedMdp(const FiniteMdp& mdp, std::shared_ptr<const MdpPolicy> policy,
                               int horizon) {
  RequirePolicy(policy);
  const reference::FiniteMdpReference infinite(mdp, *policy);
  auto finite = std::make_shared<const reference::EpisodicMdpReference>(mdp, *policy, horizon);
  return Problem(Description("finite MDP", horizon, true),
                 IndexLabels("theta", policy->ParameterCount()),
                 {.gradient = infinite.Gradient(),
                  .fisher = infinite.Fisher(),
                  .natural_gradient = IfRegular([&] { return infinite.NaturalGradient(); }),
                  .episodic_nac_limit = IfRegular([&] { return finite->EpisodicNacLimit(); }),
                  .truncation_bias = finite->Gradient() - infinite.Gradient()},
                 MdpEpisodeSampler(mdp, policy, horizon), MdpAdvantages(finite, mdp.gamma()));
}

Problem Problem::WithSampler(Sampler sampler) const {
  Problem own(description_ + ", episodes from your sampler", labels_, targets_, std::move(sampler));
  own.natgrads_sampler_ = false;
  return own;
}

EpisodeBatch Problem::Sample(RandomSeed first, int episodes) const {
  if (episodes < 1) {
    throw std::invalid_argument("a batch needs >= 1 episode, got " + std::to_string(episodes));
  }
  return sampler_(first, episodes);
}

std::vector<std::string> ThetaLabels(const GaussianLinearPolicy& policy) {
  std::vector<std::string> labels;
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    for (Eigen::Index j = 0; j < policy.state_dim(); ++j) {
      labels.push_back("K[" + std::to_string(i) + "][" + std::to_string(j) + "]");
    }
  }
  for (const std::string& eta : IndexLabels("eta", policy.action_dim())) labels.push_back(eta);
  return labels;
}

std::vector<std::string> IndexLabels(const std::string& name, Eigen::Index count) {
  std::vector<std::string> labels;
  for (Eigen::Index k = 0; k < count; ++k) {
    std::string label = name;
    label += '[';
    label += std::to_string(k);
    label += ']';
    labels.push_back(std::move(label));
  }
  return labels;
}

}  // namespace natgrad::verify
