// A policy class of your own on a finite MDP, and estimators of your own on it, verified
// against natgrad's exact gradient: implement natgrad::MdpPolicy (π(·|s) and the scores of a
// state), build the problem from it, and call VerifyUnbiased. The estimators here score the
// raw episodes with the class itself. REINFORCE with each episode's baseline from the other
// episodes passes; the same with a per-parameter baseline fit on the whole batch (the episode's
// own return in its baseline, as MushroomRL ships it) fails. Built against an installed natgrad
// and run by the test suite (installed_examples); exits 0 if both verdicts come as stated.
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "natgrad/model/finite_mdp.h"
#include "natgrad/model/mdp_policy.h"
#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"

namespace {

// A softmax over linear features of the state with a learned temperature τ:
// z_a = W_a·φ(s)/τ, π(·|s) = softmax(z), θ = [W (A×f, row by row); log τ]. Its scores:
// ∂log π_a/∂W_b = (δ_ab − π_b)φ(s)/τ, ∂log π_a/∂log τ = −(z_a − Σ_b π_b z_b).
class TemperedSoftmax final : public natgrad::MdpPolicy {
 public:
  TemperedSoftmax(Eigen::MatrixXd features, Eigen::Index actions, Eigen::VectorXd theta)
      : phi_(std::move(features)), actions_(actions), theta_(std::move(theta)) {}

  Eigen::Index state_count() const override { return phi_.rows(); }
  Eigen::Index action_count() const override { return actions_; }
  Eigen::Index ParameterCount() const override { return theta_.size(); }

  Eigen::VectorXd Probabilities(Eigen::Index s) const override {
    const Eigen::VectorXd z = Logits(s);
    const Eigen::VectorXd w = (z.array() - z.maxCoeff()).exp();
    return w / w.sum();
  }

  Eigen::MatrixXd Scores(Eigen::Index s) const override {
    const Eigen::Index f = phi_.cols();
    const Eigen::VectorXd z = Logits(s), pi = Probabilities(s);
    const double tau = std::exp(theta_(theta_.size() - 1));
    Eigen::MatrixXd scores(ParameterCount(), actions_);
    for (Eigen::Index a = 0; a < actions_; ++a) {
      for (Eigen::Index b = 0; b < actions_; ++b) {
        scores.col(a).segment(b * f, f) = ((a == b) - pi(b)) * phi_.row(s).transpose() / tau;
      }
      scores(ParameterCount() - 1, a) = -(z(a) - pi.dot(z));
    }
    return scores;
  }

 private:
  Eigen::MatrixXd phi_;  // row s: φ(s)ᵀ
  Eigen::Index actions_;
  Eigen::VectorXd theta_;

  Eigen::VectorXd Logits(Eigen::Index s) const {
    const Eigen::Index f = phi_.cols();
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        W(theta_.data(), actions_, f);
    return W * phi_.row(s).transpose() / std::exp(theta_(theta_.size() - 1));
  }
};

// A four-state corridor: action 0 moves right with probability 0.8, action 1 left with 0.8
// (else the state stays); the cost is the distance from state 3, plus 0.2 for moving left.
natgrad::FiniteMdp Corridor() {
  const int S = 4;
  std::vector<natgrad::FiniteMdp::Transitions> P;
  for (int a = 0; a < 2; ++a) {
    natgrad::FiniteMdp::Transitions move(S, S);
    for (int s = 0; s < S; ++s) {
      const int next = a == 0 ? std::min(s + 1, S - 1) : std::max(s - 1, 0);
      move.coeffRef(s, next) += 0.8;
      move.coeffRef(s, s) += 0.2;
    }
    P.push_back(move);
  }
  Eigen::MatrixXd costs(S, 2);
  for (int s = 0; s < S; ++s) costs.row(s) << 3.0 - s, 3.2 - s;
  return natgrad::FiniteMdp(P, costs, Eigen::Vector4d(0.5, 0.5, 0, 0), 0.95);
}

// REINFORCE with the policy's own scores of the raw episodes (state and action indices):
// (1/M) Σ_i (Σ_t ∇log π(a_t|s_t)) ⊙ (R_i − b_i), b_i per parameter from the batch's
// Σ ψ²R / Σ ψ² — over the other episodes (leave_one_out) or over all of them.
Eigen::VectorXd MyReinforce(const natgrad::verify::EpisodeBatch& batch,
                            const TemperedSoftmax& policy, bool leave_one_out) {
  const std::size_t M = batch.episodes.size();
  std::vector<Eigen::VectorXd> psi;
  std::vector<double> returns;
  Eigen::VectorXd numerator = Eigen::VectorXd::Zero(policy.ParameterCount());
  Eigen::VectorXd denominator = numerator;
  for (const natgrad::Episode& e : batch.episodes) {
    Eigen::VectorXd score = Eigen::VectorXd::Zero(policy.ParameterCount());
    double R = 0.0, discount = 1.0;
    for (std::size_t t = 0; t < e.costs.size(); ++t, discount *= batch.gamma) {
      score += policy.Score(static_cast<Eigen::Index>(e.states[t](0)),
                            static_cast<Eigen::Index>(e.actions[t](0)));
      R += discount * e.costs[t];
    }
    numerator += score.cwiseAbs2() * R;
    denominator += score.cwiseAbs2();
    psi.push_back(score);
    returns.push_back(R);
  }
  Eigen::VectorXd g = Eigen::VectorXd::Zero(policy.ParameterCount());
  for (std::size_t i = 0; i < M; ++i) {
    const Eigen::VectorXd own = psi[i].cwiseAbs2();
    const Eigen::VectorXd b =
        leave_one_out
            ? Eigen::VectorXd((numerator - own * returns[i])
                                  .cwiseQuotient(denominator - own)
                                  .unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; }))
            : Eigen::VectorXd(numerator.cwiseQuotient(denominator));
    g += psi[i].cwiseProduct(Eigen::VectorXd::Constant(g.size(), returns[i]) - b);
  }
  return g / static_cast<double>(M);
}

}  // namespace

int main() {
  Eigen::MatrixXd features(4, 2);  // φ(s) = (1, s/3)
  for (int s = 0; s < 4; ++s) features.row(s) << 1.0, s / 3.0;
  Eigen::VectorXd theta(5);  // W = [[0.3, 0.5], [-0.2, 0.1]], τ = e^0.2
  theta << 0.3, 0.5, -0.2, 0.1, 0.2;
  const auto policy = std::make_shared<const TemperedSoftmax>(features, 2, theta);
  const natgrad::verify::Problem problem =
      natgrad::verify::Problem::EpisodicMdp(Corridor(), policy, 8);

  natgrad::verify::VerdictOptions options;
  options.relative_tolerance = 0.1;  // δ: detect a bias of 10 % of ‖∇J_N‖
  options.batch_sizes = {5};
  options.seed = natgrad::verify::SeedFromEnvironment(11);
  const auto verdict = [&](bool leave_one_out) {
    return natgrad::verify::VerifyUnbiased(
        [&](const natgrad::verify::EpisodeBatch& batch) {
          return MyReinforce(batch, *policy, leave_one_out);
        },
        problem, options);
  };
  const natgrad::verify::VerdictReport good = verdict(true);
  std::cout << good.Describe() << "\n\n";
  const natgrad::verify::VerdictReport same_batch = verdict(false);
  std::cout << same_batch.Describe() << "\n";
  return good.passed() && same_batch.verdict == natgrad::verify::Verdict::kFail ? 0 : 1;
}
