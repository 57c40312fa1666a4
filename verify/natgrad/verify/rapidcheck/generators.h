// RapidCheck generators of the harness's problems, valid by construction, whose shrinking moves
// towards the simplest problem that is still valid, so that a property reports an estimator's
// bug on the smallest system that shows it (docs/verification.md, "Property-test your own
// estimator").
//
// LQ (GenLqCase): the closed loop A_K = A + BK is a shape matrix scaled to a chosen discounted
// spectral radius √γ·ρ(A_K) (no rejection), A = A_K − BK; Q and R = 0.1I + 0.9(I + G)(I + G)ᵀ,
// SPD with eigenvalues ≥ 0.1, and Σ_0, Σ_T = 0.1·(the same form) (the start's spread small
// next to μ_0, so that the gradient stands out of the episodes' noise); B = [I 0]ᵀ + G. Every
// G, the shape, K, η and μ_0 are entries on a grid of quarters in [−2, 2]. Shrinking: n and m
// towards 1, N towards 0, γ and the radius towards the first of their lists, every grid entry
// towards 0. The simplest LQ case is x' = u + w with Q = R = I, Σ_0 = Σ_T = 0.1I, K = 0,
// σ = σ_min + ½ and μ_0 = ½.
//
// Finite MDPs (GenMdpCase): each (s, a) moves to `branching` successors (drawn states, weights
// 1 + k/4, normalised: the sparsity), costs c(s, a) = a + grid, the start weights 1 + k/4
// normalised, φ(s, a) = [a; 0 …] + grid, θ on the grid, scaled down where needed so that no
// state's logits θᵀφ(s, ·) spread by more than `max_logit_spread` (every π(a|s) ≥
// e^{−spread}/A: an action rarer than that would put a rare event into every estimate, whose
// batch means are then far from normal at any budget a property can spend, and a correct
// estimator would fail Hotelling's T²). Shrinking: S towards 1, A towards 2,
// k and the branching towards 1, successors towards state 0, weights towards equal, the
// grid towards 0 (the uniform policy). With max_terminal > 0 the last T ∈ [0, min(max_terminal,
// S − 1)] states are terminal (absorbing at zero cost, finite_mdp.h; T shrinks towards 0), so
// that episodes end at varying lengths. Cases whose ∇J vanishes (no bias can be relative to
// it) are not generated.
//
// For the truncating families (HorizonKind::kDiscounted) N is the first of ⌈ln ε/ln γ⌉,
// doubled, at which the truncation's exact shift ‖∇J_N − ∇J‖ is at most ε‖∇J‖ (ε =
// `truncation`), so VerifyUnbiased accepts the case for any tolerance δ ≥ 100ε.
//
// The Monte Carlo seed of a check is part of the case (drawn, shrinking towards 0): RapidCheck's
// `reproduce=` replays a failure bit for bit.
#ifndef NATGRAD_VERIFY_RAPIDCHECK_GENERATORS_H_
#define NATGRAD_VERIFY_RAPIDCHECK_GENERATORS_H_

#include <vector>

#include <rapidcheck.h>

#include "natgrad/verify/problem_case.h"

namespace natgrad::verify {

struct LqCaseOptions {
  HorizonKind kind = HorizonKind::kFinite;
  int max_state_dim = 4;   // n ∈ [1, max_state_dim]
  int max_action_dim = 2;  // m ∈ [1, max_action_dim]
  // kFinite: N ∈ [min_horizon, max_horizon]. N = 0, the one-step episode, is drawn only when
  // asked for (min_horizon = 0): many bugs vanish there (a discount, a reward-to-go's offset,
  // the last step dropped), and a property would pass them on every such case.
  int min_horizon = 1;
  int max_horizon = 10;
  // Empty: {1, 0.9, 0.5} for kFinite, {0.5, 0.8, 0.9} for kDiscounted (which needs γ < 1).
  std::vector<double> gammas = {};
  std::vector<double> discounted_radii = {0.5, 0.2, 0.8, 0.9};  // √γ·ρ(A_K), each in (0, 1)
  bool nonzero_start_mean = true;  // μ_0[0] ∈ [0.5, 2]; otherwise μ_0 on the grid
  double sigma_min = 0.1;
  double truncation = 1e-4;  // ε of the truncating family's horizon

  // @throws std::invalid_argument naming the field: sizes ≥ 1, 0 ≤ min_horizon ≤ max_horizon,
  //   γ ∈ (0, 1]
  //   (< 1 for kDiscounted), radii in (0, 1), σ_min > 0, ε ∈ (0, 0.1].
  void Validate() const;
};

struct MdpCaseOptions {
  HorizonKind kind = HorizonKind::kFinite;
  int max_states = 6;                             // S ∈ [1, max_states]
  int max_actions = 3;                            // A ∈ [2, max_actions]
  int max_features = 3;                           // k ∈ [1, max_features]
  int max_branching = 3;                          // successors per (s, a) ∈ [1, max_branching]
  int min_horizon = 1;                            // kFinite: N ∈ [min_horizon, max_horizon],
  int max_horizon = 10;                           // N = 0 only when asked (see LqCaseOptions)
  std::vector<double> gammas = {0.9, 0.5, 0.95};  // each in (0, 1)
  double max_logit_spread = 2.0;
  double truncation = 1e-4;
  int max_terminal = 0;  // terminal states ∈ [0, min(max_terminal, S − 1)], the last ones

  // @throws std::invalid_argument naming the field: max_states, max_features, max_branching
  //   ≥ 1, max_actions ≥ 2, 0 ≤ min_horizon ≤ max_horizon, γ ∈ (0, 1), max_logit_spread > 0,
  //   ε ∈ (0, 0.1], max_terminal ≥ 0.
  void Validate() const;
};

// Picks for generators of one's own, inside rc::gen::exec or a property: a grid entry
// k·step, k ∈ [−8, 8], drawn as z ∈ [0, 16] decoded 0, step, −step, 2·step, …, so that
// shrinking moves it towards 0 through smaller magnitudes; and an element of a non-empty list,
// shrinking towards its first.
[[nodiscard]] double PickGridEntry(double step = 0.25);
template <class T>
[[nodiscard]] T PickFirstShrinking(const std::vector<T>& values) {
  return values[*rc::gen::inRange<std::size_t>(0, values.size())];
}

// @throws std::invalid_argument as the options' Validate, when called.
[[nodiscard]] rc::Gen<LqCase> GenLqCase(const LqCaseOptions& options = {});
[[nodiscard]] rc::Gen<MdpCase> GenMdpCase(const MdpCaseOptions& options = {});

}  // namespace natgrad::verify

// `rc::gen::arbitrary<LqCase>()` and properties taking `(const LqCase& c)`: the default options.
template <>
struct rc::Arbitrary<natgrad::verify::LqCase> {
  static Gen<natgrad::verify::LqCase> arbitrary() { return natgrad::verify::GenLqCase(); }
};
template <>
struct rc::Arbitrary<natgrad::verify::MdpCase> {
  static Gen<natgrad::verify::MdpCase> arbitrary() { return natgrad::verify::GenMdpCase(); }
};

#endif  // NATGRAD_VERIFY_RAPIDCHECK_GENERATORS_H_
