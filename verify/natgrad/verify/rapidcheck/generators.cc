#include "natgrad/verify/rapidcheck/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "natgrad/math/option_checks.h"
#include "natgrad/math/stein_equation.h"
#include "natgrad/verify/random_mdp.h"

namespace natgrad::verify {
namespace {

constexpr int kGridSteps = 8;  // the grid: k·step for k ∈ [−8, 8]
constexpr int kMaxTruncatedHorizon = 1 << 14;
// ‖∇J‖ at or below this: no bias can be measured relative to it (the grid's costs are O(1)).
constexpr double kVanishingGradient = 1e-9;

Eigen::MatrixXd PickGridMatrix(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = PickGridEntry();
  }
  return M;
}

// 1 + k/4, k ∈ [0, 8], shrinking towards 1: a positive weight.
double PickWeight() { return 1.0 + *rc::gen::inRange(0, kGridSteps + 1) / 4.0; }

// 0.1I + 0.9(I + G)(I + G)ᵀ: SPD with eigenvalues ≥ 0.1, I when G = 0.
Eigen::MatrixXd PickSpd(Eigen::Index n) {
  const Eigen::MatrixXd L = Eigen::MatrixXd::Identity(n, n) + PickGridMatrix(n, n) / 2.0;
  return 0.1 * Eigen::MatrixXd::Identity(n, n) + 0.9 * L * L.transpose();
}

// The factor ≤ 1 that brings the largest spread of one state's logits (rows s·A … s·A + A − 1
// of `logits`) down to `cap`.
double LogitSpreadScale(const Eigen::VectorXd& logits, Eigen::Index actions, double cap) {
  double spread = 0.0;
  for (Eigen::Index row = 0; row < logits.size(); row += actions) {
    const auto state = logits.segment(row, actions);
    spread = std::max(spread, state.maxCoeff() - state.minCoeff());
  }
  return spread > cap ? cap / spread : 1.0;
}

void ValidateGammas(const std::vector<double>& gammas, bool may_be_one) {
  if (gammas.empty()) throw std::invalid_argument("gammas: must not be empty");
  for (std::size_t i = 0; i < gammas.size(); ++i) {
    RequireOptionIn("gammas[" + std::to_string(i) + "]", gammas[i], 0.0, 1.0,
                    may_be_one ? Bounds::kOpenBelow : Bounds::kOpen);
  }
}

// The first of ⌈ln ε/ln γ⌉·2^j whose exact truncation shift is at most ε‖∇J‖.
template <class Case>
Case WithTruncatedHorizon(Case c, double truncation, double gamma) {
  c.horizon = static_cast<int>(std::ceil(std::log(truncation) / std::log(gamma)));
  for (; c.horizon <= kMaxTruncatedHorizon; c.horizon *= 2) {
    const ProblemTargets targets = c.ToProblem().targets();
    const double gradient = targets.gradient.norm();
    if (gradient <= kVanishingGradient) return c;  // refused by the generator's filter
    if (targets.truncation_bias.norm() <= truncation * gradient) return c;
  }
  std::string rule = "truncation: no horizon up to ";
  throw std::invalid_argument(rule += std::to_string(kMaxTruncatedHorizon) +
                                      " truncates the infinite horizon this closely");
}

void RequireHorizons(int min_horizon, int max_horizon) {
  RequireOptionAtLeast("min_horizon", min_horizon, 0);
  if (max_horizon < min_horizon) {
    throw std::invalid_argument(
        "max_horizon: must be >= min_horizon (" + std::to_string(min_horizon) + "), got " +
        std::to_string(max_horizon) + " (min_horizon = 0 allows the one-step episode, N = 0)");
  }
}

}  // namespace

double PickGridEntry(double step) {
  const int z = *rc::gen::inRange(0, 2 * kGridSteps + 1);
  const int k = (z + 1) / 2;
  return (z % 2 == 1 ? k : -k) * step;
}

void LqCaseOptions::Validate() const {
  RequireOptionAtLeast("max_state_dim", max_state_dim, 1);
  RequireOptionAtLeast("max_action_dim", max_action_dim, 1);
  RequireHorizons(min_horizon, max_horizon);
  if (!gammas.empty()) ValidateGammas(gammas, kind == HorizonKind::kFinite);
  if (discounted_radii.empty()) throw std::invalid_argument("discounted_radii: must not be empty");
  for (std::size_t i = 0; i < discounted_radii.size(); ++i) {
    RequireOptionIn("discounted_radii[" + std::to_string(i) + "]", discounted_radii[i], 0.0, 1.0,
                    Bounds::kOpen);
  }
  RequireOptionPositive("sigma_min", sigma_min);
  RequireOptionIn("truncation", truncation, 0.0, 0.1, Bounds::kOpenBelow);
}

void MdpCaseOptions::Validate() const {
  RequireOptionAtLeast("max_states", max_states, 1);
  RequireOptionAtLeast("max_actions", max_actions, 2);
  RequireOptionAtLeast("max_features", max_features, 1);
  RequireOptionAtLeast("max_branching", max_branching, 1);
  RequireHorizons(min_horizon, max_horizon);
  ValidateGammas(gammas, false);
  RequireOptionPositive("max_logit_spread", max_logit_spread);
  RequireOptionIn("truncation", truncation, 0.0, 0.1, Bounds::kOpenBelow);
  RequireOptionAtLeast("max_terminal", max_terminal, 0);
}

rc::Gen<LqCase> GenLqCase(const LqCaseOptions& options) {
  options.Validate();
  const bool finite = options.kind == HorizonKind::kFinite;
  std::vector<double> gammas = options.gammas;
  if (gammas.empty()) {
    gammas = finite ? std::vector<double>{1.0, 0.9, 0.5} : std::vector<double>{0.5, 0.8, 0.9};
  }
  return rc::gen::exec([options, gammas, finite] {
    const Eigen::Index n = *rc::gen::inRange(1, options.max_state_dim + 1);
    const Eigen::Index m = *rc::gen::inRange(1, options.max_action_dim + 1);
    const int horizon =
        finite ? *rc::gen::inRange(options.min_horizon, options.max_horizon + 1) : 0;
    const double gamma = PickFirstShrinking(gammas);
    const double radius = PickFirstShrinking(options.discounted_radii);

    // A_K = shape scaled to √γ·ρ(A_K) = radius (a nilpotent shape stays as it is: ρ = 0).
    Eigen::MatrixXd closed_loop = PickGridMatrix(n, n);
    const double rho = SpectralRadius(closed_loop);
    if (rho > 0.0) closed_loop *= radius / (std::sqrt(gamma) * rho);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Identity(n, m) + PickGridMatrix(n, m);
    const Eigen::MatrixXd K = PickGridMatrix(m, n);
    const Eigen::VectorXd eta = PickGridMatrix(m, 1);
    Eigen::VectorXd mu0 = PickGridMatrix(n, 1);
    if (options.nonzero_start_mean) mu0(0) = 0.5 + *rc::gen::inRange(0, 7) / 4.0;
    const Eigen::MatrixXd Q = PickSpd(n), R = PickSpd(m), Sigma0 = 0.1 * PickSpd(n);
    const Eigen::MatrixXd SigmaT = 0.1 * PickSpd(n);
    LqCase c{
        .system = LinearQuadraticSystem(closed_loop - B * K, B, Q, R, Sigma0, SigmaT, mu0, gamma),
        .policy = GaussianLinearPolicy(K, eta, options.sigma_min),
        .horizon = horizon,
        .kind = options.kind,
        .seed = *rc::gen::arbitrary<std::uint64_t>()};
    return finite ? c : WithTruncatedHorizon(std::move(c), options.truncation, gamma);
  });
}

rc::Gen<MdpCase> GenMdpCase(const MdpCaseOptions& options) {
  options.Validate();
  const bool finite = options.kind == HorizonKind::kFinite;
  const rc::Gen<MdpCase> any = rc::gen::exec([options, finite] {
    const Eigen::Index S = *rc::gen::inRange(1, options.max_states + 1);
    const Eigen::Index A = *rc::gen::inRange(2, options.max_actions + 1);
    const Eigen::Index k = *rc::gen::inRange(1, options.max_features + 1);
    const int branching = *rc::gen::inRange(1, options.max_branching + 1);
    const int horizon =
        finite ? *rc::gen::inRange(options.min_horizon, options.max_horizon + 1) : 0;
    const double gamma = PickFirstShrinking(options.gammas);
    const Eigen::Index terminal =
        options.max_terminal > 0 ? *rc::gen::inRange<Eigen::Index>(
                                       0, std::min<Eigen::Index>(options.max_terminal, S - 1) + 1)
                                 : 0;

    std::vector<FiniteMdp::Transitions> P;
    for (Eigen::Index a = 0; a < A; ++a) {
      std::vector<Eigen::Triplet<double>> entries;
      for (Eigen::Index s = 0; s < S; ++s) {
        std::vector<std::pair<Eigen::Index, double>> successors;
        double total = 0.0;
        for (int b = 0; b < branching; ++b) {
          successors.emplace_back(*rc::gen::inRange<Eigen::Index>(0, S), PickWeight());
          total += successors.back().second;
        }
        for (const auto& [next, w] : successors) entries.emplace_back(s, next, w / total);
      }
      FiniteMdp::Transitions M(S, S);
      M.setFromTriplets(entries.begin(), entries.end());  // repeated successors add up
      P.push_back(std::move(M));
    }
    Eigen::MatrixXd costs = PickGridMatrix(S, A);
    for (Eigen::Index a = 0; a < A; ++a) costs.col(a).array() += static_cast<double>(a);
    Eigen::VectorXd start(S);
    for (Eigen::Index s = 0; s < S; ++s) start(s) = PickWeight();
    start /= start.sum();
    Eigen::MatrixXd features = PickGridMatrix(S * A, k);
    for (Eigen::Index row = 0; row < S * A; ++row) features(row, 0) += static_cast<double>(row % A);
    Eigen::VectorXd theta = PickGridMatrix(k, 1);
    theta *= LogitSpreadScale(features * theta, A, options.max_logit_spread);
    MdpCase c{.mdp = WithLastStatesTerminal(FiniteMdp(std::move(P), costs, start, gamma), terminal),
              .policy = GibbsPolicy(S, A, std::move(features), theta),
              .horizon = horizon,
              .kind = options.kind,
              .seed = *rc::gen::arbitrary<std::uint64_t>()};
    return finite ? c : WithTruncatedHorizon(std::move(c), options.truncation, gamma);
  });
  return rc::gen::suchThat(any, [](const MdpCase& c) {
    return c.ToProblem().targets().gradient.norm() > kVanishingGradient;
  });
}

}  // namespace natgrad::verify
