// The episodic Natural Actor-Critic's critic (Table 2, steps 4.1–4.3 and 5.2): per episode
//
//   φ̂_e = [Σ_{t=0}^{N} γ^t ∇log π(u_t|x_t); 1],  r_e = Σ_t γ^t c_t,
//   A ← A + φ̂_e φ̂_eᵀ,  b ← b + φ̂_e r_e,   [w; v] = A⁻¹b,   after an actor step A ← βA, b ← βb.
//
// (The paper orders φ̂ as [1, ∇log πᵀ]ᵀ; the order does not change the solution.) v estimates
// V^π(x_0), the optimal constant baseline. Without the constant (EnacBaseline::kNone) it
// regresses on the score sums alone. With EnacBaseline::kStartState the 1 becomes the start state's
// features φ(x_0) (EpisodeScores::start_features), so that φ(x_0)ᵀv fits V^π(x_0) when start states
// are random: E[ψ | x_0] = 0 decouples w from v in the normal equations, so the limit of w is
// the same, and the returns' spread due to x_0 no longer enters w's error (docs/estimators.md:
// on the noise-free cart-pole 10° instead of 76° at 20 episodes). What w estimates: with
// γ = 1 the natural gradient F_N⁻¹∇J_N of the finite horizon; with γ < 1 the limit
// FiniteHorizonLqReference::EpisodicNacLimit(), (Σ_t γ^{2t}F_t)⁻¹ Σ_t γ^{2t}∇_t J.
#ifndef NATGRAD_ESTIMATORS_EPISODIC_NAC_H_
#define NATGRAD_ESTIMATORS_EPISODIC_NAC_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/estimators/score_sums.h"
#include "natgrad/math/regularised_solve.h"
#include "natgrad/model/gaussian_linear_policy.h"
#include "natgrad/rollout/episode.h"

namespace natgrad {

// The regressors beside the score sums in φ̂_e.
enum class EnacBaseline {
  kNone,        // none: w alone fits the returns
  kConstant,    // Table 2's 1: v = V^π(x_0) for a fixed start state
  kStartState,  // φ(x_0), the start state's features: φ(x_0)ᵀv ≈ V^π(x_0) for random x_0
};

struct EpisodicNacSolution {
  Eigen::VectorXd w;  // the natural-gradient estimate (of the cost: step θ ← θ − αw)
  // The baseline's weights: [V^π(x_0)] for kConstant, v with V^π(x_0) ≈ φ(x_0)ᵀv for
  // kStartState, empty for kNone.
  Eigen::VectorXd v;
  SolveDiagnostics diagnostics;
};

class EpisodicNacCritic {
 public:
  // @throws std::invalid_argument if parameter_count < 1.
  EpisodicNacCritic(Eigen::Index parameter_count, EnacBaseline baseline);

  // Steps 4.1–4.2 for one episode of `policy`. @throws std::invalid_argument if the policy
  //   does not fit the episode or has another parameter count.
  void Add(const Episode& episode, const GaussianLinearPolicy& policy, double gamma);
  // The same for an episode already scored (its discounted costs include γ^t; the scores get
  //   it here). @throws std::invalid_argument if its parameter count differs, it has not
  //   one cost per score column, or (kStartState) it has no start features or another number
  //   of them than the first episode.
  void Add(const EpisodeScores& scored, double gamma);
  // Step 5.2: A ← βA, b ← βb. @throws std::invalid_argument unless β ∈ [0, 1].
  void Forget(double beta);
  // Step 4.3, by RegularisedSolve. @throws std::invalid_argument before the first episode.
  EpisodicNacSolution Solve() const;

  double effective_episodes() const { return episodes_; }

 private:
  Eigen::Index parameter_count_;
  EnacBaseline baseline_;
  Eigen::MatrixXd A_;  // for kStartState sized by the first episode's start features
  Eigen::VectorXd b_;
  double episodes_ = 0.0;
};

// Table 2 over a batch of episodes of one policy.
EpisodicNacSolution EstimateEpisodicNac(const std::vector<Episode>& episodes,
                                        const GaussianLinearPolicy& policy, double gamma,
                                        EnacBaseline baseline);
// @throws std::invalid_argument as RequireScoredEpisodes.
EpisodicNacSolution EstimateEpisodicNac(const std::vector<EpisodeScores>& scored, double gamma,
                                        EnacBaseline baseline);

}  // namespace natgrad

#endif  // NATGRAD_ESTIMATORS_EPISODIC_NAC_H_
