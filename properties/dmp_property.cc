// Properties of the movement primitive (docs/dmp.md) on random weights, durations, starts and
// goals: convergence to the goal, exact time scaling, translation invariance, and the fit that
// recovers a primitive's own weights.
#include <cmath>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/dmp/dmp_fit.h"
#include "natgrad/rollout/random_stream.h"

namespace natgrad::properties {
namespace {

struct Case {
  double tau, y0, g;
  Eigen::VectorXd w;
};

// τ ∈ [0.2, 2] s, start and goal in [−2, 2] rad at least 0.05 apart, weights up to ±scale
// (10³ on the forcing term of a unit reach is a strong movement; the late kernels need more).
rc::Gen<Case> Cases() {
  return rc::gen::apply(
      [](int tau_ms, int y0_mrad, int reach_mrad, double scale, std::uint64_t seed) {
        RandomEngine engine = RandomStream(seed, 0);
        const int reach = reach_mrad >= 0 ? reach_mrad + 50 : reach_mrad - 50;
        return Case{tau_ms / 1000.0, y0_mrad / 1000.0, (y0_mrad + reach) / 1000.0,
                    scale * StandardNormalVector(10, engine)};
      },
      rc::gen::inRange(200, 2001), rc::gen::inRange(-2000, 2001), rc::gen::inRange(-2000, 2001),
      rc::gen::element(0.0, 10.0, 300.0, 3000.0), rc::gen::arbitrary<std::uint64_t>());
}

MovementPrimitive Primitive(double tau, double dt, int steps,
                            DmpIntegrator integrator = DmpIntegrator::kExactHold) {
  const DmpConstants c;
  return MovementPrimitive(c, GaussianBasis::EvenlyTimed(10, c.alpha_x), tau, dt, steps,
                           integrator);
}

RC_GTEST_PROP(MovementPrimitive, AnyWeightsConvergeToTheGoal, ()) {
  // After 4τ the phase is e^{−100/3} ≈ 3e-15, the forcing term is gone and the critically
  // damped system has decayed by (1 + 50)e^{−50} ≈ 1e-20 from wherever the movement left it.
  const Case c = *Cases();
  const int steps = 2000;
  const DmpTrajectory t = Primitive(c.tau, 4.0 * c.tau / steps, steps).Rollout(c.y0, c.g, c.w);
  const double scale = std::max(1.0, t.position.cwiseAbs().maxCoeff());
  RC_ASSERT(std::abs(t.position(steps) - c.g) <= 1e-8 * scale);
  RC_ASSERT(std::abs(t.velocity(steps)) <= 1e-6 * scale / c.tau);
}

RC_GTEST_PROP(MovementPrimitive, ZeroWeightsGiveTheCriticallyDampedResponse, ()) {
  // With w = 0 and β_z = α_z/4: y − g = (y_0 − g)(1 + ωt)e^{−ωt}, ω = α_z/(2τ). The exact hold
  // is that response at every sample whatever the step (dt from τ/2000 to τ/10: round-off,
  // 1e-12 of the reach); semi-implicit Euler is first order, so over [0, τ] its largest
  // deviation halves with dt (ratio 2 ± 0.1), and at dt = τ/4000 it stays below 0.2 % of the
  // reach (measured: 1.6e-3 at any τ, since the discrete system depends on dt/τ alone).
  const Case c = *Cases();
  const auto deviation = [&](int steps, DmpIntegrator integrator) {
    const MovementPrimitive p = Primitive(c.tau, c.tau / steps, steps, integrator);
    const DmpTrajectory t = p.Rollout(c.y0, c.g, Eigen::VectorXd::Zero(10));
    const double omega = p.constants().alpha_z / (2.0 * c.tau);
    double worst = 0.0;
    for (int k = 0; k <= steps; ++k) {
      const double s = omega * k * p.dt();
      worst =
          std::max(worst, std::abs(t.position(k) - c.g - (c.y0 - c.g) * (1 + s) * std::exp(-s)));
    }
    return worst;
  };
  const int exact_steps = *rc::gen::inRange(10, 2001);
  RC_ASSERT(deviation(exact_steps, DmpIntegrator::kExactHold) <= 1e-12 * std::abs(c.g - c.y0));
  const double coarse = deviation(2000, DmpIntegrator::kSemiImplicitEuler),
               fine = deviation(4000, DmpIntegrator::kSemiImplicitEuler);
  RC_ASSERT(std::abs(coarse / fine - 2.0) <= 0.1);
  RC_ASSERT(fine <= 2e-3 * std::abs(c.g - c.y0));
}

RC_GTEST_PROP(MovementPrimitive, ScalingTauScalesTimeExactly, ()) {
  // The step depends on dt/τ only: τ·s with dt·s gives the same positions at t·s and
  // velocities divided by s (round-off only).
  const Case c = *Cases();
  const double s = *rc::gen::element(0.5, 2.0, 3.0);
  const DmpTrajectory a = Primitive(c.tau, 0.005, 100).Rollout(c.y0, c.g, c.w);
  const DmpTrajectory b = Primitive(s * c.tau, s * 0.005, 100).Rollout(c.y0, c.g, c.w);
  const double scale = std::max(1.0, a.position.cwiseAbs().maxCoeff());
  RC_ASSERT((a.position - b.position).cwiseAbs().maxCoeff() <= 1e-12 * scale);
  RC_ASSERT((a.velocity - s * b.velocity).cwiseAbs().maxCoeff() <= 1e-9 * scale / c.tau);
}

RC_GTEST_PROP(MovementPrimitive, TranslatingStartAndGoalTranslatesTheTrajectory, ()) {
  const Case c = *Cases();
  const double shift = *rc::gen::element(-1.5, 0.25, 3.0);
  const MovementPrimitive p = Primitive(c.tau, 0.005, 100);
  const DmpTrajectory a = p.Rollout(c.y0, c.g, c.w);
  const DmpTrajectory b = p.Rollout(c.y0 + shift, c.g + shift, c.w);
  const double scale = std::max(1.0, a.position.cwiseAbs().maxCoeff() + std::abs(shift));
  RC_ASSERT(((b.position.array() - shift) - a.position.array()).abs().maxCoeff() <= 1e-12 * scale);
  RC_ASSERT((b.velocity - a.velocity).cwiseAbs().maxCoeff() <= 1e-9 * scale / c.tau);
}

RC_GTEST_PROP(DmpFit, FittingAPrimitivesTrajectoryRecoversItsWeights, ()) {
  // The forcing targets of a primitive's own rollout are exact but for round-off of
  // α_zβ_z·|y − g| per sample, which Φ divides by the reach g − y_0 and the solve amplifies by
  // κ(Φ) ≤ 1e5: the weights come back to 1e-7 of that scale.
  const Case c = *Cases();
  const MovementPrimitive p = Primitive(c.tau, c.tau / 100.0, 100);  // samples span [0, τ]
  const DmpTrajectory t = p.Rollout(c.y0, c.g, c.w);
  const Eigen::VectorXd fitted = FitByRegression(p, t, c.g, RegressionKind::kGlobal);
  const double k = p.constants().alpha_z * p.constants().beta_z;
  const double scale =
      c.w.norm() + k * (t.position.array() - c.g).abs().maxCoeff() / std::abs(c.g - c.y0);
  RC_ASSERT((fitted - c.w).norm() <= 1e-7 * scale);
}

}  // namespace
}  // namespace natgrad::properties
