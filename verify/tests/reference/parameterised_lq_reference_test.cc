// The LQ references in any parameterisation θ ↦ (K, Σ): each against finite differences of its
// own J, and natgrad's parameterisation through the general path against the specialised one.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "natgrad/model/gaussian_parameterisation.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/verify/random_lq_problem.h"
#include "natgrad/verify/richardson_gradient.h"
#include "support/matrix_expect.h"

namespace natgrad::reference {
namespace parameterised_lq_reference_test {

constexpr double kGradientTolerance = 1e-6;  // analytic vs Richardson FD: natgrad's bound
constexpr double kRoundOff = 1e-11;          // two closed-form routes, O(N·n³) flops each
// Two solves of F w = g (natgrad's block solve, a dense LDLT): round-off times F's condition
// number, below 10³ on these systems.
constexpr double kSolveRoundOff = 1e3 * kRoundOff;

// Provenance: a random 3-state, 2-action system (seed 43, γ = 0.95, μ_0 ≠ 0) under each
// covariance map, at a gain near the drawn policy's and covariance parameters of both signs.
struct Case {
  verify::RandomLqProblem problem;
  GaussianParameterisation map;
  Eigen::VectorXd theta;
};

Case MapCase(CovarianceParameters kind) {
  RandomEngine engine = RandomStream(43, 0);
  verify::RandomLqProblem problem =
      verify::DrawRandomLqProblem({.state_dim = 3, .action_dim = 2, .gamma = 0.95}, engine);
  Eigen::Matrix2d fixed;
  fixed << 0.5, 0.1, 0.1, 0.3;
  GaussianParameterisation map{3, 2, kind, fixed, 0.1};
  Eigen::VectorXd theta(map.ParameterCount());
  theta.head(6) = problem.policy.Theta().head(6);
  theta.tail(map.ParameterCount() - 6) =
      Eigen::Vector3d(0.8, -0.4, 0.6).head(map.ParameterCount() - 6);
  return {std::move(problem), map, theta};
}

class ReferenceInEveryMap : public ::testing::TestWithParam<CovarianceParameters> {};

INSTANTIATE_TEST_SUITE_P(Covariance, ReferenceInEveryMap,
                         ::testing::Values(CovarianceParameters::kFixed, CovarianceParameters::kStd,
                                           CovarianceParameters::kLogStd,
                                           CovarianceParameters::kSoftplusStd,
                                           CovarianceParameters::kLogisticStd,
                                           CovarianceParameters::kCholesky),
                         [](const auto& info) { return CovarianceParametersName(info.param); });

TEST_P(ReferenceInEveryMap, FiniteHorizonGradientIsTheDerivativeOfJ) {
  const Case c = MapCase(GetParam());
  for (int horizon : {0, 1, 25}) {
    SCOPED_TRACE(::testing::Message() << "N = " << horizon);
    const FiniteHorizonLqReference ref(c.problem.system, c.map.At(c.theta), horizon);
    const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
        [&](const Eigen::VectorXd& t) {
          return FiniteHorizonLqReference(c.problem.system, c.map.At(t), horizon).J();
        },
        c.theta);
    EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance);
    // F_N w = ∇J_N for the natural gradient w, and eNAC's limit solves its own system.
    EXPECT_MATRICES_NEAR(ref.Fisher() * ref.NaturalGradient(), ref.Gradient(),
                         kRoundOff * ref.Gradient().norm());
    EXPECT_MATRICES_NEAR(ref.EpisodicNacFisher() * ref.EpisodicNacLimit(),
                         ref.EpisodicNacGradient(), kRoundOff * ref.EpisodicNacGradient().norm());
  }
}

TEST_P(ReferenceInEveryMap, DiscountedGradientIsTheDerivativeOfJ) {
  const Case c = MapCase(GetParam());
  const DiscountedLqReference ref(c.problem.system, c.map.At(c.theta));
  const verify::RichardsonGradient fd = verify::RichardsonDifferentiate(
      [&](const Eigen::VectorXd& t) {
        return DiscountedLqReference(c.problem.system, c.map.At(t)).J();
      },
      c.theta);
  EXPECT_MATRICES_NEAR(ref.Gradient(), fd.gradient, kGradientTolerance);
  EXPECT_MATRICES_NEAR(ref.Fisher() * ref.NaturalGradient(), ref.Gradient(),
                       kRoundOff * ref.Gradient().norm());
  // A long finite horizon converges to the infinite one (γ^N = 0.95^800 ≈ 1e-18).
  const FiniteHorizonLqReference finite(c.problem.system, c.map.At(c.theta), 800);
  EXPECT_NEAR(finite.J(), ref.J(), kRoundOff * ref.J());
  EXPECT_MATRICES_NEAR(finite.Gradient(), ref.Gradient(), kRoundOff * ref.Gradient().norm());
}

TEST(ParameterisedLqReference, NatgradsPolicyThroughTheGeneralPathIsTheSpecialisedOne) {
  // Provenance: n ∈ {2, 4}, m ∈ {1, 3}, γ ∈ {0.7, 0.99}; seed 44.
  RandomEngine engine = RandomStream(44, 0);
  for (Eigen::Index n : {2, 4}) {
    for (Eigen::Index m : {1, 3}) {
      for (double gamma : {0.7, 0.99}) {
        SCOPED_TRACE(::testing::Message() << "n=" << n << " m=" << m << " gamma=" << gamma);
        const verify::RandomLqProblem p =
            verify::DrawRandomLqProblem({.state_dim = n, .action_dim = m, .gamma = gamma}, engine);
        const ParameterisedGaussianPolicy general = Parameterised(p.policy);
        const FiniteHorizonLqReference special_n(p.system, p.policy, 25);
        const FiniteHorizonLqReference general_n(p.system, general, 25);
        EXPECT_NEAR(general_n.J(), special_n.J(), kRoundOff * special_n.J());
        EXPECT_MATRICES_NEAR(general_n.Gradient(), special_n.Gradient(),
                             kRoundOff * special_n.Gradient().norm());
        EXPECT_MATRICES_NEAR(general_n.Fisher(), special_n.Fisher(),
                             kRoundOff * special_n.Fisher().norm());
        EXPECT_MATRICES_NEAR(general_n.NaturalGradient(), special_n.NaturalGradient(),
                             kSolveRoundOff * special_n.NaturalGradient().norm());
        EXPECT_MATRICES_NEAR(general_n.EpisodicNacLimit(), special_n.EpisodicNacLimit(),
                             kSolveRoundOff * special_n.EpisodicNacLimit().norm());
        const DiscountedLqReference special(p.system, p.policy), general_inf(p.system, general);
        EXPECT_NEAR(general_inf.J(), special.J(), kRoundOff * special.J());
        EXPECT_MATRICES_NEAR(general_inf.Gradient(), special.Gradient(),
                             kRoundOff * special.Gradient().norm());
        EXPECT_MATRICES_NEAR(general_inf.Fisher(), special.Fisher(),
                             kRoundOff * special.Fisher().norm());
        EXPECT_MATRICES_NEAR(general_inf.CompatibleWeights(), special.CompatibleWeights(),
                             kSolveRoundOff * special.CompatibleWeights().norm());
      }
    }
  }
}

}  // namespace parameterised_lq_reference_test
}  // namespace natgrad::reference
