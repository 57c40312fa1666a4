// Fitting movement primitives to templates: Ceres against the closed-form regressions.
#include "natgrad/dmp/dmp_fit.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/QR>
#include <gtest/gtest.h>

#include "support/matrix_expect.h"
#include "support/refusal.h"

namespace natgrad {
namespace dmp_fit_test {

MovementPrimitive Primitive(double tau,
                            DmpIntegrator integrator = DmpIntegrator::kSemiImplicitEuler) {
  const DmpConstants c;
  return MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), tau, 0.005, 100,
                           integrator);
}

constexpr DmpIntegrator kIntegrators[] = {DmpIntegrator::kSemiImplicitEuler,
                                          DmpIntegrator::kExactHold};

Eigen::VectorXd SomeWeights() {
  Eigen::VectorXd w(10);
  w << 30, -60, 120, 250, -300, 500, -800, 1200, 1500, -2000;
  return w;
}

// The positions y_1 … y_N are affine in w: the least-squares w from n + 1 rollouts and QR,
// a route independent of Ceres' automatic derivatives and Levenberg–Marquardt.
Eigen::VectorXd PositionLeastSquares(const MovementPrimitive& p, const DmpTrajectory& demo,
                                     double goal) {
  const Eigen::Index n = p.weight_count();
  const double y0 = demo.position(0);
  const Eigen::VectorXd free = p.Rollout(y0, goal, Eigen::VectorXd::Zero(n)).position;
  Eigen::MatrixXd M(p.steps(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    M.col(i) = (p.Rollout(y0, goal, Eigen::VectorXd::Unit(n, i)).position - free).tail(p.steps());
  }
  return M.colPivHouseholderQr().solve((demo.position - free).tail(p.steps()));
}

TEST(DmpFit, GlobalRegressionRecoversTheWeightsOfAPrimitivesOwnRollout) {
  // The forcing targets are exact (round-off), and Φ has full column rank; for the exact hold
  // the targets are the held values, regressed on the features at the steps' midpoints.
  for (DmpIntegrator integrator : kIntegrators) {
    const MovementPrimitive p = Primitive(0.5, integrator);
    const DmpTrajectory demo = p.Rollout(0.1, 0.9, SomeWeights());
    EXPECT_MATRICES_NEAR(FitByRegression(p, demo, 0.9, RegressionKind::kGlobal), SomeWeights(),
                         1e-8);
  }
}

TEST(DmpFit, CeresFindsTheExactLeastSquaresFitOfAMinimumJerkTemplate) {
  for (DmpIntegrator integrator : kIntegrators) {
    SCOPED_TRACE(static_cast<int>(integrator));
    const MovementPrimitive p = Primitive(0.5, integrator);
    const DmpTrajectory demo = MinimumJerkTemplate(p, 0.0, 1.2);
    const DmpFitSummary fit = FitWithCeres(p, demo, 1.2);
    EXPECT_TRUE(fit.converged) << fit.message;
    // The problem is badly conditioned in w (late kernels barely move the positions), so the
    // routes are compared by what they fit: Ceres' rms error is at most 1e-8 above the least
    // squares optimum (measured 5e-9 for the exact hold) and the trajectories agree to 1e-6
    // of the reach (measured below 1e-7 for semi-implicit Euler, 2.9e-7 for the exact hold,
    // whose flat direction is flatter).
    const Eigen::VectorXd oracle = PositionLeastSquares(p, demo, 1.2);
    const Eigen::VectorXd oracle_positions = p.Rollout(0.0, 1.2, oracle).position;
    EXPECT_MATRICES_NEAR(p.Rollout(0.0, 1.2, fit.weights).position, oracle_positions, 1e-6);
    const double oracle_rms =
        std::sqrt((oracle_positions - demo.position).tail(p.steps()).squaredNorm() / p.steps());
    EXPECT_LE(fit.rms_position_error, (1.0 + 1e-8) * oracle_rms);
    EXPECT_LE(oracle_rms, (1.0 + 1e-12) * fit.rms_position_error);
    // 10 basis functions reproduce minimum jerk within 0.25 % of the 1.2 rad reach (measured
    // 2.41e-3 and 2.14e-3 rad rms, 0.20 % and 0.18 %).
    EXPECT_LT(fit.rms_position_error, 2.5e-3 * 1.2);
  }
}

TEST(DmpFit, RegressionsAgreeWithCeresWhereBothApply) {
  // The global regression fits the forcing term, Ceres the positions: on a template that a
  // primitive produced both are exact and agree; locally weighted regression is approximate
  // with overlapping kernels, and its reproduction of minimum jerk is measured against Ceres.
  const MovementPrimitive p = Primitive(0.5);
  const DmpTrajectory own = p.Rollout(0.0, 1.0, SomeWeights());
  EXPECT_MATRICES_NEAR(FitWithCeres(p, own, 1.0).weights,
                       FitByRegression(p, own, 1.0, RegressionKind::kGlobal), 1e-6);
  const DmpTrajectory jerk = MinimumJerkTemplate(p, 0.0, 1.0);
  const auto rms = [&](const Eigen::VectorXd& w) {
    return std::sqrt((p.Rollout(0.0, 1.0, w).position - jerk.position).squaredNorm() / 101.0);
  };
  const double ceres = FitWithCeres(p, jerk, 1.0).rms_position_error;
  const double global = rms(FitByRegression(p, jerk, 1.0, RegressionKind::kGlobal));
  const double local = rms(FitByRegression(p, jerk, 1.0, RegressionKind::kLocallyWeighted));
  EXPECT_LE(ceres, global * (1.0 + 1e-9));  // it minimises exactly this error
  EXPECT_LT(local, 0.1);  // within 10 % of the reach (measured 7.0 %, Ceres 0.20 %)
}

TEST(DmpFit, CeresRecoversTheDurationAndTheWeights) {
  // A template made with τ = 0.5 s, fitted by a primitive that starts from τ = 0.45 s: the
  // automatic derivatives in τ pass through either integrator's step.
  for (DmpIntegrator integrator : kIntegrators) {
    SCOPED_TRACE(static_cast<int>(integrator));
    const DmpTrajectory demo = Primitive(0.5, integrator).Rollout(0.0, 1.0, SomeWeights());
    const DmpFitSummary fit =
        FitWithCeres(Primitive(0.45, integrator), demo, 1.0, {.fit_tau = true});
    EXPECT_TRUE(fit.converged) << fit.message;
    EXPECT_NEAR(fit.tau, 0.5, 1e-7);
    EXPECT_MATRICES_NEAR(fit.weights, SomeWeights(), 1e-5);
    EXPECT_LT(fit.rms_position_error, 1e-9);
  }
}

TEST(DmpFit, FittingTheWidthsNeverFitsWorse) {
  const MovementPrimitive p = Primitive(0.5);
  const DmpTrajectory jerk = MinimumJerkTemplate(p, 0.0, 1.0);
  const DmpFitSummary fixed = FitWithCeres(p, jerk, 1.0);
  const DmpFitSummary free = FitWithCeres(p, jerk, 1.0, {.fit_widths = true});
  EXPECT_LE(free.rms_position_error, fixed.rms_position_error * (1.0 + 1e-9));
}

TEST(DmpFit, RejectsATemplateThatDoesNotFit) {
  const MovementPrimitive p = Primitive(0.5);
  DmpTrajectory demo = MinimumJerkTemplate(p, 0.0, 1.0);
  EXPECT_EQ(testing::RefusalOf([&] { FitByRegression(p, demo, 0.0, RegressionKind::kGlobal); }),
            "a template must start away from a finite goal, got start 0 and goal 0");
  demo.position.conservativeResize(50);
  EXPECT_THROW(FitWithCeres(p, demo, 1.0), std::invalid_argument);
}

}  // namespace dmp_fit_test
}  // namespace natgrad
