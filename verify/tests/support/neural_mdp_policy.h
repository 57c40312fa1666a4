// A policy of a user's own on a finite MDP, not natgrad's: a one-hidden-layer network on state
// features, logits z = W₂ tanh(W₁φ(s) + b₁) + b₂ and π(·|s) = softmax(z), with
// θ = [vec W₁ (row-major), b₁, vec W₂ (row-major), b₂]. Its scores by back-propagation:
// ∂log π(a|s)/∂z = e_a − π, δh = W₂ᵀ(e_a − π), δ = δh ⊙ (1 − h²), then ∂/∂W₂ = (e_a − π)hᵀ,
// ∂/∂b₂ = e_a − π, ∂/∂W₁ = δφᵀ, ∂/∂b₁ = δ.
#ifndef NATGRAD_VERIFY_TESTS_SUPPORT_NEURAL_MDP_POLICY_H_
#define NATGRAD_VERIFY_TESTS_SUPPORT_NEURAL_MDP_POLICY_H_

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "natgrad/model/mdp_policy.h"

namespace natgrad::testing {

class NeuralMdpPolicy final : public MdpPolicy {
 public:
  // Row s of `features` is φ(s)ᵀ (S×f); `hidden` units; A actions.
  NeuralMdpPolicy(Eigen::MatrixXd features, Eigen::Index hidden, Eigen::Index actions,
                  Eigen::VectorXd theta)
      : features_(std::move(features)),
        hidden_(hidden),
        actions_(actions),
        theta_(std::move(theta)) {}

  static Eigen::Index Parameters(Eigen::Index f, Eigen::Index hidden, Eigen::Index actions) {
    return hidden * f + hidden + actions * hidden + actions;
  }
  NeuralMdpPolicy WithTheta(Eigen::VectorXd theta) const {
    return NeuralMdpPolicy(features_, hidden_, actions_, std::move(theta));
  }
  const Eigen::VectorXd& theta() const { return theta_; }

  Eigen::Index state_count() const override { return features_.rows(); }
  Eigen::Index action_count() const override { return actions_; }
  Eigen::Index ParameterCount() const override { return theta_.size(); }

  Eigen::VectorXd Probabilities(Eigen::Index s) const override {
    const Eigen::VectorXd z = W2() * Hidden(s) + b2();
    const Eigen::VectorXd w = (z.array() - z.maxCoeff()).exp();
    return w / w.sum();
  }

  Eigen::MatrixXd Scores(Eigen::Index s) const override {
    const Eigen::Index f = features_.cols(), H = hidden_, A = actions_;
    const Eigen::VectorXd phi = features_.row(s).transpose(), h = Hidden(s);
    const Eigen::VectorXd pi = Probabilities(s);
    Eigen::MatrixXd scores(ParameterCount(), A);
    for (Eigen::Index a = 0; a < A; ++a) {
      const Eigen::VectorXd dz = Eigen::VectorXd::Unit(A, a) - pi;
      const Eigen::VectorXd delta =
          (W2().transpose() * dz).cwiseProduct((1.0 - h.array().square()).matrix());
      Eigen::VectorXd column(ParameterCount());
      Eigen::Index at = 0;
      for (Eigen::Index i = 0; i < H; ++i, at += f) column.segment(at, f) = delta(i) * phi;
      column.segment(at, H) = delta;
      at += H;
      for (Eigen::Index i = 0; i < A; ++i, at += H) column.segment(at, H) = dz(i) * h;
      column.segment(at, A) = dz;
      scores.col(a) = column;
    }
    return scores;
  }

 private:
  Eigen::MatrixXd features_;
  Eigen::Index hidden_, actions_;
  Eigen::VectorXd theta_;

  Eigen::Index f() const { return features_.cols(); }
  Eigen::MatrixXd W1() const {
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        theta_.data(), hidden_, f());
  }
  Eigen::VectorXd b1() const { return theta_.segment(hidden_ * f(), hidden_); }
  Eigen::MatrixXd W2() const {
    return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        theta_.data() + hidden_ * f() + hidden_, actions_, hidden_);
  }
  Eigen::VectorXd b2() const { return theta_.tail(actions_); }
  Eigen::VectorXd Hidden(Eigen::Index s) const {
    return (W1() * features_.row(s).transpose() + b1()).array().tanh().matrix();
  }
};

// Provenance: S states of f features φ(s)_j = sin(1 + 3s + j), θ_p = 0.5·cos(2p + 1), `hidden`
// units, A actions: deterministic, every π(a|s) in (0, 1).
inline NeuralMdpPolicy SmallNeuralMdpPolicy(Eigen::Index S, Eigen::Index f, Eigen::Index hidden,
                                            Eigen::Index A) {
  Eigen::MatrixXd features(S, f);
  for (Eigen::Index s = 0; s < S; ++s) {
    for (Eigen::Index j = 0; j < f; ++j) features(s, j) = std::sin(1.0 + 3.0 * s + j);
  }
  Eigen::VectorXd theta(NeuralMdpPolicy::Parameters(f, hidden, A));
  for (Eigen::Index p = 0; p < theta.size(); ++p) theta(p) = 0.5 * std::cos(2.0 * p + 1.0);
  return NeuralMdpPolicy(std::move(features), hidden, A, std::move(theta));
}

}  // namespace natgrad::testing

#endif  // NATGRAD_VERIFY_TESTS_SUPPORT_NEURAL_MDP_POLICY_H_
