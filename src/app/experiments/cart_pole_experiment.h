// The paper's experiment 4.1: 100 initial policies drawn uniformly from
// K ∈ [10 ± 400, 15 ± 400, −90 ± 400, −25 ± 400], σ ∈ 0.5 ± 0.4 (η = log(1/(σ − σ_min) − 1)),
// rejecting those whose J does not exist (√γ·ρ(A+BK) ≥ 1, the correct condition); each is
// then improved by one method, and the summary says how fast they get within 1 % of
// J* = J(K*, σ_min). Runs are independent and parallel (OpenMP, or the ranks of an MPI job
// through `work_sharing`); policy i draws from RandomStream(seed, i) alone, so the result does
// not depend on the number of threads or ranks.
#ifndef NATGRAD_APP_EXPERIMENTS_CART_POLE_EXPERIMENT_H_
#define NATGRAD_APP_EXPERIMENTS_CART_POLE_EXPERIMENT_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "natgrad/learners/episodic_learner.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/learners/trace.h"
#include "natgrad/math/work_sharing.h"

namespace natgrad::app {

enum class CartPoleMethod { kNac, kVanilla, kNatural, kEnac, kReinforce, kGpomdp };

// The method named "nac", "vanilla", …, if one is; the names, comma-separated.
std::optional<CartPoleMethod> FindCartPoleMethod(const std::string& name);
std::string CartPoleMethodName(CartPoleMethod method);
std::string CartPoleMethodNames();

struct CartPoleExperimentOptions {
  CartPoleMethod method = CartPoleMethod::kNac;
  double gamma = 0.95;
  double noise_scale = 1.0;  // Σ_T = noise_scale · 0.01Σ_0 (1: the paper; 0: deterministic)
  int policies = 100;
  std::uint64_t seed = 1;
  double minutes = 10.0;  // simulated time per policy
  NacOptions nac;         // kNac (max_transitions is set from `minutes`)
  // kVanilla, kNatural: transitions between updates (0.5 s, NAC's minimum), and the natural
  // gradient's step rule (NAC's: the true natural gradient is NAC with an exact critic).
  long long update_interval = 30;
  StepRule natural_step = NacOptions().step;
  // kVanilla: fixed steps α tried, the best (fewest minutes to 1 %, then lowest final J, as a
  // median over the policies) is used.
  std::vector<double> vanilla_grid = {1e-3, 3e-3, 1e-2, 3e-2, 1e-1, 3e-1, 1.0, 3.0};
  // kEnac, kReinforce, kGpomdp (updates set from `minutes`): 5 episodes of 1 s per update;
  // eNAC steps as NAC does, REINFORCE and GPOMDP with the vanilla grid's best α = 1, both
  // inside the same Fisher trust region of length 2.
  EpisodicOptions episodic;
  StepRule likelihood_ratio_step{StepRule::Kind::kFixed, 1.0, 1.0, 2.0};
  bool paired_baselines = false;  // kNac: also run the true gradients at NAC's update times
  // The vanilla step by the rule of kVanilla's grid (fewest median minutes to 1 %) over
  // kPairedVanillaGrid at NAC's update times, γ = 0.99, deterministic transitions: α = 0.3, 1,
  // 3, 10, 30 reach 1 % for 0, 97, 100, 0, 0 % of the policies (docs/learners.md).
  double paired_vanilla_step = 3.0;
  static constexpr char kPairedVanillaGrid[] = "{0.3, 1, 3, 10, 30}";
  // Where the policies' runs are computed: null, on this process's threads; else shared out
  // by it (every rank of an MPI job runs the experiment with the same options and its own
  // natgrad::mpi::MpiWorkSharing, and every rank gets the whole result).
  const WorkSharing* work_sharing = nullptr;

  // Far above any useful noise, and far below the scale at which the costs overflow (at
  // 1e308 every policy's J is infinite).
  static constexpr double kMaxNoiseScale = 1e6;

  // @throws std::invalid_argument naming the field and the rule it breaks: γ ∉ (0, 1),
  //   noise_scale ∉ [0, kMaxNoiseScale], policies < 1, minutes not > 0, update_interval < 1,
  //   or a nested option the experiment sets itself (nac.max_transitions and
  //   nac.seconds_per_transition, episodic.updates, episodic.seconds_per_step and
  //   episodic.step: from `minutes`, the cart-pole's 60 Hz and nac.step or
  //   likelihood_ratio_step) changed from its default, or as the nested options' Validate
  //   ("nac.lambda: …"), the step rules', an empty vanilla_grid or one of its steps or
  //   paired_vanilla_step not finite and > 0.
  void Validate() const;
};

// How fast a set of runs gets within 1 % of J*: the share by 10 simulated minutes, and the
// quartiles over all policies of the first minute with J ≤ 1.01·J* (a policy that never gets
// there counts as infinitely slow; a quartile that is infinite is absent).
struct ConvergenceSummary {
  double fraction_within_1pct_10min = 0.0;
  std::optional<double> q25_minutes_to_1pct, median_minutes_to_1pct, q75_minutes_to_1pct;
};

ConvergenceSummary Summarise(const std::vector<LearnerSummary>& runs, double J_opt);

struct CartPoleSummary : ConvergenceSummary {
  double J_opt = 0.0;         // J(K*, σ_min)
  double vanilla_step = 0.0;  // the chosen α (kVanilla only)
};

struct CartPoleExperiment {
  std::vector<GaussianLinearPolicy> initial;
  std::vector<LearnerSummary> runs;  // run i from initial[i]
  CartPoleSummary summary;
  // kNac with paired_baselines: the true vanilla (α = paired_vanilla_step) and natural
  // gradients, each updating its own copy of policy i at the sample counts where NAC updated
  // policy i (the paper's comparison, section 4.1).
  std::vector<LearnerSummary> paired_vanilla, paired_natural;
  ConvergenceSummary paired_vanilla_summary, paired_natural_summary;
};

// @throws std::invalid_argument if count < 1 or no stable policy is found in 10⁶ draws.
std::vector<GaussianLinearPolicy> DrawPaperInitialPolicies(const LinearQuadraticSystem& system,
                                                           int count, std::uint64_t seed);

// The first simulated minute at which J ≤ target, if any.
std::optional<double> MinutesToReach(const Trace& trace, double target);

// @throws std::invalid_argument as CartPoleExperimentOptions::Validate.
CartPoleExperiment RunCartPoleExperiment(const CartPoleExperimentOptions& options);

}  // namespace natgrad::app

#endif  // NATGRAD_APP_EXPERIMENTS_CART_POLE_EXPERIMENT_H_
