// The harness's one seam: a Problem couples a sampler (a RandomSeed → a batch of episodes) with the
// exact targets an estimator on those episodes can be judged against. It is built from each problem
// family the library has a closed form for:
//
//   FiniteHorizonLq   LQ system, Gaussian linear policy (natgrad's own, or any parameterisation
//                     θ ↦ (K, Σ) as a ParameterisedGaussianPolicy), episodes of costs c_0 … c_N;
//                     targets ∇J_N, F_N = Σ_t E[F(θ, x_t)], F_N⁻¹∇J_N (FiniteHorizonLqReference)
//   DiscountedLq      the same episodes as estimates of the infinite horizon: ∇J, F (eq. 18,
//                     d^π normalised), F⁻¹∇J (DiscountedLqReference); the truncation at N
//                     shifts an unbiased ∇J_N estimator by the exact ∇J_N − ∇J, which the
//                     targets carry (truncation_bias) so a check can refuse a horizon too short
//   EpisodicMdp       finite MDP, natgrad's Gibbs policy or any MdpPolicy (a table of π and
//                     its Jacobian, a user's class), episodes of c_0 … c_N (EpisodicMdpReference)
//   DiscountedMdp     the same episodes against the infinite horizon (FiniteMdpReference)
//   ReachingProblem   the movement-primitive task (reaching_problem.h, with the dmp component)
//
// and, for each, the limit of Table 2's eNAC w on the problem's own episodes,
// (Σ_t γ^{2t}F_t)⁻¹ Σ_t γ^{2t}∂_t J, which is F_N⁻¹∇J_N only when γ = 1.
//
// Episode e of a batch drawn at RandomSeed {seed, s} uses stream s + e: a batch is a pure
// function of (seed, s, count), so a verdict is replayed by its seed.
#ifndef NATGRAD_VERIFY_PROBLEM_H_
#define NATGRAD_VERIFY_PROBLEM_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/model/parameterised_gaussian_policy.h"
#include "natgrad/rollout/episode.h"
#include "natgrad/rollout/scored_episode.h"

namespace natgrad::verify {

// One batch of episodes of one policy, in the forms an estimator may want.
struct EpisodeBatch {
  // Every family: per episode the score columns ∇log π(a_t|s_t), the costs γ^t c_t and (LQ)
  // the start state's features; what natgrad's scored estimators take as they are.
  std::vector<EpisodeScores> scored;
  // The raw episodes: states x_0 … x_{N+1}, actions, costs c_t (undiscounted). LQ: the
  // vectors themselves; finite MDPs: each state and action index as a 1-vector. Empty for the
  // reaching task, whose policy acts open loop on the forcing term (score and cost are all
  // its episodes carry).
  std::vector<Episode> episodes;
  double gamma = 1.0;
  // The LQ families' policy (what Score(x, u) of a hand-written estimator needs): natgrad's
  // own in `policy`, one of any parameterisation in `parameterised_policy`; null otherwise.
  std::shared_ptr<const GaussianLinearPolicy> policy;
  std::shared_ptr<const ParameterisedGaussianPolicy> parameterised_policy;
  // A batch that a user's sampler made in another language, for the user's estimator as it
  // is (the Python bindings: the object the sampler returned); null from C++ samplers.
  std::shared_ptr<const void> foreign;
};

struct ProblemTargets {
  Eigen::VectorXd gradient;            // ∇J_N, or ∇J for the infinite-horizon families
  Eigen::MatrixXd fisher;              // F_N, or F (eq. 18)
  Eigen::VectorXd natural_gradient;    // fisher⁻¹·gradient (eq. 20)
  Eigen::VectorXd episodic_nac_limit;  // Table 2's w as episodes → ∞, on these episodes
  // E[unbiased estimator of ∇J_N] − gradient: zero for the finite-horizon families,
  // ∇J_N − ∇J when episodes truncate an infinite horizon.
  Eigen::VectorXd truncation_bias;
};

class Problem {
 public:
  using Sampler = std::function<EpisodeBatch(RandomSeed first, int episodes)>;
  // For one of the problem's episodes, its exact discounted advantages γ^t A_t(x_t, u_t),
  // t = 0 … N (A_t = Q_t − V_t of the finite horizon N, whatever the target's horizon): what the
  // value control variate weighs the scores with (episode_controls.h).
  using Advantages = std::function<Eigen::VectorXd(const Episode&)>;

  // `advantages` may be empty (a family without them).
  // @throws std::invalid_argument if the labels or targets do not have one entry per
  //   parameter, or the sampler is empty.
  Problem(std::string description, std::vector<std::string> labels, ProblemTargets targets,
          Sampler sampler, Advantages advantages = {});

  // @throws std::invalid_argument if the horizon is < 0, the policy does not fit the system or
  //   MDP, or a reference does not exist (the messages of the references: an unstable
  //   discounted closed loop, γ = 1 for a discounted family, a singular Fisher matrix).
  [[nodiscard]] static Problem FiniteHorizonLq(const LinearQuadraticSystem& system,
                                               const GaussianLinearPolicy& policy, int horizon);
  [[nodiscard]] static Problem DiscountedLq(const LinearQuadraticSystem& system,
                                            const GaussianLinearPolicy& policy, int horizon);
  // The same two families in the user's θ (labels "theta[p]"): targets by the chain rule,
  // scores ∇_θ log π of the user's θ, the same episodes as natgrad's policy of the same π.
  [[nodiscard]] static Problem FiniteHorizonLq(const LinearQuadraticSystem& system,
                                               const ParameterisedGaussianPolicy& policy,
                                               int horizon);
  [[nodiscard]] static Problem DiscountedLq(const LinearQuadraticSystem& system,
                                            const ParameterisedGaussianPolicy& policy, int horizon);
  [[nodiscard]] static Problem EpisodicMdp(const FiniteMdp& mdp, const GibbsPolicy& policy,
                                           int horizon);
  [[nodiscard]] static Problem DiscountedMdp(const FiniteMdp& mdp, const GibbsPolicy& policy,
                                             int horizon);
  // The same two families for any policy (labels "theta[p]"): the problem keeps the policy,
  // which its sampler evaluates at every step. @throws std::invalid_argument also if the
  //   policy is null.
  [[nodiscard]] static Problem EpisodicMdp(const FiniteMdp& mdp,
                                           std::shared_ptr<const MdpPolicy> policy, int horizon);
  [[nodiscard]] static Problem DiscountedMdp(const FiniteMdp& mdp,
                                             std::shared_ptr<const MdpPolicy> policy, int horizon);

  // Bring your own sampler: the same targets, batches from `sampler` (your simulator's
  // episodes in EpisodeBatch's layout, drawn from the randomness of `first` alone so that a
  // verdict replays). The verdicts then judge your estimator on your episodes against the
  // model's exact targets; check the sampler itself with VerifyLqSampler (sampler_check.h).
  // No control variates are fit on such batches: their known means hold for the model's
  // episodes only. @throws std::invalid_argument if the sampler is empty.
  [[nodiscard]] Problem WithSampler(Sampler sampler) const;
  // False for a problem from WithSampler.
  bool natgrads_sampler() const { return natgrads_sampler_; }

  // Episode e draws from first.Offset(e).
  // @throws std::invalid_argument if episodes < 1.
  [[nodiscard]] EpisodeBatch Sample(RandomSeed first, int episodes) const;

  const std::string& description() const { return description_; }
  // θ's entries by name ("K[0][1]", "eta[0]", "theta[2]", "w[3]"), in θ's order.
  const std::vector<std::string>& labels() const { return labels_; }
  const ProblemTargets& targets() const { return targets_; }
  // Empty for the reaching task, a problem from WithSampler, and an LQ horizon whose tables
  // exceed FiniteHorizonLqAdvantages' memory.
  const Advantages& advantages() const { return advantages_; }

 private:
  std::string description_;
  std::vector<std::string> labels_;
  ProblemTargets targets_;
  Sampler sampler_;
  Advantages advantages_;
  bool natgrads_sampler_ = true;
};

// The names of θ = [vec K (row-major); η]: "K[i][j]", then "eta[i]".
[[nodiscard]] std::vector<std::string> ThetaLabels(const GaussianLinearPolicy& policy);
// "<name>[0]", "<name>[1]", …
[[nodiscard]] std::vector<std::string> IndexLabels(const std::string& name, Eigen::Index count);

}  // namespace natgrad::verify

#endif  // NATGRAD_VERIFY_PROBLEM_H_
