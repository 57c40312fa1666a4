#include "natgrad/reference/finite_mdp_reference.h"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/exact_number.h"
#include "natgrad/math/fisher_solve.h"
#include "natgrad/math/matrix_checks.h"
#include "natgrad/reference/policy_chain.h"

namespace natgrad::reference {
namespace {

// Above this κ∞(M) a second state is tried as the pin r (the most visited one, d^π's mode): a
// transient pin leaves M nearly singular as γ → 1, a recurrent one of a unichain P_π does not.
constexpr double kRepinCondition = 1e6;

// The solves of M = I − γP_π + e_r e_rᵀ at one pin r (docs/derivations.md, "Finite MDPs",
// *γ close to 1*): every result is O(1) in 1/(1 − γ) except t, which is one division.
struct PinnedSolves {
  Eigen::Index pin;
  Eigen::VectorXd h;  // V − V(r)·1, relative value
  double t;           // V(r)
  Eigen::VectorXd d;  // d^π = (1 − γ)η, normalised
  double condition;  // κ∞(M) = ‖M‖∞‖M⁻¹‖∞, ‖M⁻¹‖∞ = max(M⁻¹1) as M⁻¹ ≥ 0
};

PinnedSolves SolvePinned(const PolicyChain& chain, const Eigen::VectorXd& start, double gamma,
                         Eigen::Index pin, const SparseSystemFactory& solver) {
  const Eigen::Index S = start.size();
  Eigen::SparseMatrix<double> M(S, S);
  M.setIdentity();
  M.coeffRef(pin, pin) += 1.0;
  M -= gamma * chain.P;
  M.makeCompressed();
  const double norm = (M.cwiseAbs() * Eigen::VectorXd::Ones(S)).maxCoeff();  // ‖M‖∞
  const std::unique_ptr<SparseSystem> system = solver(
      std::move(M), "finite MDP's I − γP_π + e_r e_rᵀ (r = state " + std::to_string(pin) + ")");

  // Values: y = M⁻¹c_π, w = M⁻¹1 give (I − γP_π)(y − (y_r/w_r)w) = c_π − (y_r/w_r)1, so
  // h = y − (y_r/w_r)w and V = h + t1 with (1 − γ)t = y_r/w_r.
  const Eigen::VectorXd y = system->Solve(chain.c);
  const Eigen::VectorXd w = system->Solve(Eigen::VectorXd::Ones(S));
  const double shift = y(pin) / w(pin);
  // Occupancy: Mᵀη = p₀ + η(r)e_r, so d^π = (1 − γ)η = M⁻ᵀ((1 − γ)p₀ + κe_r), one solve, with
  // κ = (1 − γ)η(r) fixed by Σd^π = 1: 1ᵀM⁻ᵀ = wᵀ gives (1 − γ)p₀ᵀw + κw_r = 1.
  const double kappa = (1.0 - (1.0 - gamma) * start.dot(w)) / w(pin);
  Eigen::VectorXd occupancy_source = (1.0 - gamma) * start;
  occupancy_source(pin) += kappa;
  return {.pin = pin,
          .h = y - shift * w,
          .t = shift / (1.0 - gamma),
          .d = system->SolveTransposed(occupancy_source),
          .condition = norm * w.maxCoeff()};
}

Eigen::Index MostLikely(const Eigen::VectorXd& p) {
  Eigen::Index index = 0;
  p.maxCoeff(&index);
  return index;
}

}  // namespace

FiniteMdpReference::FiniteMdpReference(const FiniteMdp& mdp, const MdpPolicy& policy,
                                       const SparseSystemFactory& solver)
    : gamma_(mdp.gamma()) {
  const Eigen::Index S = mdp.state_count(), A = mdp.action_count(), k = policy.ParameterCount();
  const PolicyChain chain = MakePolicyChain(mdp, policy);
  const Eigen::MatrixXd& pi = chain.pi;

  PinnedSolves solves = SolvePinned(chain, mdp.start(), gamma_, MostLikely(mdp.start()), solver);
  if (solves.condition > kRepinCondition && MostLikely(solves.d) != solves.pin) {
    solves = SolvePinned(chain, mdp.start(), gamma_, MostLikely(solves.d), solver);
  }
  if (!(solves.condition <= kMaxCondition)) {
    throw std::invalid_argument(
        "finite MDP at gamma = " + FormatExactNumber(gamma_) +
        ": I − γP_π + e_r e_rᵀ has condition number " + FormatNumber(solves.condition) + " > " +
        FormatNumber(kMaxCondition) +
        " (relative accuracy 1e-6 not assured): the policy's chain has more than one recurrent "
        "class, or mixes too slowly for this gamma (1 - gamma = " +
        FormatExactNumber(1.0 - gamma_) + "); the average-cost reference is the limit gamma → 1");
  }
  condition_ = solves.condition;
  d_ = std::move(solves.d);
  V_ = solves.h + Eigen::VectorXd::Constant(S, solves.t);
  J_ = solves.t + mdp.start().dot(solves.h);

  // Q = c + γP_aV = Q_h + γt with Q_h = c + γP_a h: the gradient weighs Q_h, as Σ_a π∇log π = 0
  // removes the constant γt, whose size ~ 1/(1 − γ) would otherwise swamp the differences.
  Eigen::MatrixXd relative_q(S, A);
  for (Eigen::Index a = 0; a < A; ++a) {
    relative_q.col(a) = mdp.costs().col(a) + gamma_ * (mdp.P(a) * solves.h);
  }
  Q_ = relative_q.array() + gamma_ * solves.t;

  gradient_ = Eigen::VectorXd::Zero(k);
  fisher_ = Eigen::MatrixXd::Zero(k, k);
  for (Eigen::Index s = 0; s < S; ++s) {
    if (d_(s) == 0.0 || mdp.terminal(s)) continue;    // no action is taken at a terminal state
    const Eigen::MatrixXd scores = policy.Scores(s);  // k×A
    const Eigen::VectorXd weights = pi.row(s).transpose();
    gradient_.noalias() += d_(s) * scores * weights.cwiseProduct(relative_q.row(s).transpose());
    fisher_.noalias() += d_(s) * scores * weights.asDiagonal() * scores.transpose();
  }
  gradient_ /= 1.0 - gamma_;  // η = d^π/(1 − γ) in eq. 12
}

Eigen::VectorXd FiniteMdpReference::NaturalGradient() const {
  return SolveFisherSystem(fisher_, gradient_, "finite MDP");
}

}  // namespace natgrad::reference
