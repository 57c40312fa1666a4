// The finite-MDP references for a policy of the user's own (a one-hidden-layer network,
// support/neural_mdp_policy.h), against independent routes: Richardson differences of J for
// ∇J (episodic, discounted and average-cost), the information equality F = −E[∇ψ] for the
// Fisher matrix (∇ψ by Richardson differences of the scores), and natgrad's Gibbs policy
// tabulated (TabularMdpPolicy) against the Gibbs policy itself; a user's class whose
// probabilities do not sum to 1 is refused, naming the state; a parameter subset (Restricted)
// has the selected entries of the full references.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/model/tabular_mdp_policy.h"
#include "natgrad/reference/average_cost_mdp_reference.h"
#include "natgrad/reference/episodic_mdp_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/rollout/random_stream.h"
#include "natgrad/verify/random_mdp.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"
#include "support/neural_mdp_policy.h"
#include "support/refusal.h"

namespace natgrad::reference {
namespace any_mdp_policy_test {

using testing::NeuralMdpPolicy;

constexpr double kGradientTolerance = 1e-7;  // analytic vs Richardson FD of smooth J
// ∇π/π after π∇log π (two roundings an entry), then the same sums: targets to round-off.
constexpr double kTabulatedTolerance = 1e-12;

// Provenance: verify::DrawRandomMdp, 6 states, 3 actions, seed 17, γ = 0.9; the network has
// 3 features and 4 hidden units (31 parameters).
struct Case {
  FiniteMdp mdp;
  NeuralMdpPolicy policy;
};
Case NeuralCase() {
  RandomEngine engine = RandomStream(17, 0);
  const verify::RandomMdp r =
      verify::DrawRandomMdp({.states = 6, .actions = 3, .features = 4, .gamma = 0.9}, engine);
  return {r.mdp, testing::SmallNeuralMdpPolicy(6, 3, 4, 3)};
}

TEST(AnyMdpPolicy, GradientsOfANeuralPolicyAreTheDerivativesOfItsCost) {
  const Case c = NeuralCase();
  const Eigen::VectorXd& theta = c.policy.theta();
  const auto at = [&](const Eigen::VectorXd& t) { return c.policy.WithTheta(t); };
  const EpisodicMdpReference episodic(c.mdp, c.policy, 7);
  EXPECT_MATRICES_NEAR(
      episodic.Gradient(),
      verify::RichardsonDifferentiate(
          [&](const Eigen::VectorXd& t) { return EpisodicMdpReference(c.mdp, at(t), 7).J(); },
          theta)
          .gradient,
      kGradientTolerance);
  const FiniteMdpReference discounted(c.mdp, c.policy);
  EXPECT_MATRICES_NEAR(
      discounted.Gradient(),
      verify::RichardsonDifferentiate(
          [&](const Eigen::VectorXd& t) { return FiniteMdpReference(c.mdp, at(t)).J(); }, theta)
          .gradient,
      kGradientTolerance);
  const AverageCostMdpReference average(c.mdp, c.policy);
  EXPECT_MATRICES_NEAR(
      average.Gradient(),
      verify::RichardsonDifferentiate(
          [&](const Eigen::VectorXd& t) { return AverageCostMdpReference(c.mdp, at(t)).eta(); },
          theta)
          .gradient,
      kGradientTolerance);
}

TEST(AnyMdpPolicy, TheFisherMatrixIsMinusTheExpectedDerivativeOfTheScore) {
  // F = Σ_s d(s) Σ_a π(a|s) ψψᵀ (eq. 18) equals −Σ_s d(s) Σ_a π(a|s) ∂ψ(s, a)/∂θ, as
  // Σ_a ∇π(a|s) = 0 at every θ; ∂ψ/∂θ row by row by Richardson differences.
  const Case c = NeuralCase();
  const FiniteMdpReference ref(c.mdp, c.policy);
  const Eigen::Index d = c.policy.ParameterCount();
  Eigen::MatrixXd minus_expected_hessian = Eigen::MatrixXd::Zero(d, d);
  for (Eigen::Index s = 0; s < c.mdp.state_count(); ++s) {
    const Eigen::VectorXd pi = c.policy.Probabilities(s);
    for (Eigen::Index a = 0; a < c.mdp.action_count(); ++a) {
      for (Eigen::Index p = 0; p < d; ++p) {
        const Eigen::VectorXd row =
            verify::RichardsonDifferentiate(
                [&](const Eigen::VectorXd& t) { return c.policy.WithTheta(t).Score(s, a)(p); },
                c.policy.theta())
                .gradient;
        minus_expected_hessian.row(p) -= ref.StateDistribution()(s) * pi(a) * row.transpose();
      }
    }
  }
  EXPECT_MATRICES_NEAR(ref.Fisher(), minus_expected_hessian, kGradientTolerance);
}

TEST(AnyMdpPolicy, AGibbsPolicyTabulatedHasTheGibbsPolicysReferences) {
  RandomEngine engine = RandomStream(18, 0);
  const verify::RandomMdp r =
      verify::DrawRandomMdp({.states = 9, .actions = 3, .features = 4, .gamma = 0.9}, engine);
  const TabularMdpPolicy table = Tabulate(r.policy);
  const EpisodicMdpReference gibbs_episodic(r.mdp, r.policy, 6), table_episodic(r.mdp, table, 6);
  EXPECT_DOUBLE_EQ(table_episodic.J(), gibbs_episodic.J());
  EXPECT_MATRICES_NEAR(table_episodic.Gradient(), gibbs_episodic.Gradient(), kTabulatedTolerance);
  EXPECT_MATRICES_NEAR(table_episodic.Fisher(), gibbs_episodic.Fisher(), kTabulatedTolerance);
  EXPECT_MATRICES_NEAR(table_episodic.Advantages(3), gibbs_episodic.Advantages(3), 0.0);
  const FiniteMdpReference gibbs(r.mdp, r.policy), tabulated(r.mdp, table);
  EXPECT_EQ(tabulated.J(), gibbs.J());
  EXPECT_MATRICES_NEAR(tabulated.Gradient(), gibbs.Gradient(), kTabulatedTolerance);
  EXPECT_MATRICES_NEAR(tabulated.Fisher(), gibbs.Fisher(), kTabulatedTolerance);
  const AverageCostMdpReference gibbs_average(r.mdp, r.policy), table_average(r.mdp, table);
  EXPECT_EQ(table_average.eta(), gibbs_average.eta());
  EXPECT_MATRICES_NEAR(table_average.DiscountedTraceGradient(0.5),
                       gibbs_average.DiscountedTraceGradient(0.5), kTabulatedTolerance);
}

TEST(AnyMdpPolicy, ARestrictedPolicyHasTheSelectedEntriesOfTheFullReferences) {
  const Case c = NeuralCase();
  const auto full = std::make_shared<const NeuralMdpPolicy>(c.policy);
  const std::vector<Eigen::Index> free = {7, 0, 30};
  const std::shared_ptr<const MdpPolicy> part = Restricted(full, free);
  EXPECT_EQ(part->ParameterCount(), 3);
  const FiniteMdpReference whole(c.mdp, *full), restricted(c.mdp, *part);
  EXPECT_EQ(restricted.J(), whole.J());
  EXPECT_MATRICES_NEAR(restricted.Gradient(), Eigen::VectorXd(whole.Gradient()(free)),
                       kTabulatedTolerance);
  EXPECT_MATRICES_NEAR(restricted.Fisher(), Eigen::MatrixXd(whole.Fisher()(free, free)),
                       kTabulatedTolerance);
  EXPECT_EQ(testing::RefusalOf([&] {
              (void)Restricted(full, {3, 31});
            }),
            "free parameter index 31 must lie in [0, 31)");
  EXPECT_EQ(testing::RefusalOf([&] {
              (void)Restricted(full, {3, 3});
            }),
            "free parameter index 3 is given twice");
  EXPECT_EQ(testing::RefusalOf([&] { (void)Restricted(full, {}); }),
            "a restricted policy needs >= 1 free parameter");
}

// A user's class whose probabilities at state 2 sum to 1.01.
class OffByOnePercent final : public MdpPolicy {
 public:
  explicit OffByOnePercent(NeuralMdpPolicy policy) : policy_(std::move(policy)) {}
  Eigen::Index state_count() const override { return policy_.state_count(); }
  Eigen::Index action_count() const override { return policy_.action_count(); }
  Eigen::Index ParameterCount() const override { return policy_.ParameterCount(); }
  Eigen::VectorXd Probabilities(Eigen::Index s) const override {
    return (s == 2 ? 1.01 : 1.0) * policy_.Probabilities(s);
  }
  Eigen::MatrixXd Scores(Eigen::Index s) const override { return policy_.Scores(s); }

 private:
  NeuralMdpPolicy policy_;
};

TEST(AnyMdpPolicy, AUsersPolicyWhoseProbabilitiesDoNotSumToOneIsRefused) {
  const Case c = NeuralCase();
  const OffByOnePercent broken(c.policy);
  const std::string refusal = testing::RefusalOf([&] { FiniteMdpReference(c.mdp, broken); });
  EXPECT_EQ(refusal.rfind("pi(.|s) at state 2 must be A = 3 numbers >= 0 that sum "
                          "to 1, got [",
                          0),
            0U)
      << refusal;
  EXPECT_NE(testing::RefusalOf([&] { EpisodicMdpReference(c.mdp, broken, 3); }), "");
}

}  // namespace any_mdp_policy_test
}  // namespace natgrad::reference
