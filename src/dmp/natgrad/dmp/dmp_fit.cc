#include "natgrad/dmp/dmp_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/QR>
#include <ceres/ceres.h>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"

namespace natgrad {
namespace {

void RequireTemplate(const MovementPrimitive& p, const DmpTrajectory& demo, double goal) {
  const Eigen::Index samples = p.steps() + 1;
  RequireShape("template positions", demo.position, samples, 1);
  RequireShape("template velocities", demo.velocity, samples, 1);
  RequireShape("template accelerations", demo.acceleration, samples, 1);
  RequireFinite("template positions", demo.position);
  RequireFinite("template velocities", demo.velocity);
  RequireFinite("template accelerations", demo.acceleration);
  if (!std::isfinite(goal) || demo.position(0) == goal) {
    throw std::invalid_argument("a template must start away from a finite goal, got start " +
                                FormatNumber(demo.position(0)) + " and goal " + FormatNumber(goal));
  }
}

// The rollout's positions y_1 … y_N against the template's, for parameters
// [w (n); τ (fit_tau); h (n, fit_widths)] in that order, each its own parameter block.
class TrajectoryResidual {
 public:
  TrajectoryResidual(const MovementPrimitive& p, const DmpTrajectory& demo, double goal,
                     bool fit_tau, bool fit_widths)
      : p_(p), demo_(demo), goal_(goal), fit_tau_(fit_tau), fit_widths_(fit_widths) {}

  template <typename T>
  bool operator()(T const* const* blocks, T* residuals) const {
    const Eigen::Index n = p_.weight_count();
    const int N = p_.steps();
    const T* w = blocks[0];
    const T tau = fit_tau_ ? blocks[1][0] : T(p_.tau());
    std::vector<T> h(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      h[i] = fit_widths_ ? blocks[fit_tau_ ? 2 : 1][i] : T(p_.basis().widths()(i));
    }
    const double y0 = demo_.position(0), g = goal_;
    std::vector<T> forcing(N), phi(n), y(N + 1);
    for (int k = 0; k < N; ++k) {
      const T x =
          MovementPrimitive::ForcingPhase(p_.constants(), p_.integrator(), tau, p_.dt(), k, N);
      GaussianBasis::Features(x, p_.basis().centres(), h.data(), phi.data());
      forcing[k] = T(0.0);
      for (Eigen::Index i = 0; i < n; ++i) forcing[k] += (g - y0) * phi[i] * w[i];
    }
    MovementPrimitive::IntegratePositions(p_.constants(), p_.integrator(), tau, p_.dt(), y0, g,
                                          forcing.data(), N, y.data());
    for (int k = 1; k <= N; ++k) residuals[k - 1] = y[k] - demo_.position(k);
    return true;
  }

 private:
  const MovementPrimitive& p_;
  const DmpTrajectory& demo_;
  double goal_;
  bool fit_tau_, fit_widths_;
};

}  // namespace

Eigen::VectorXd FitByRegression(const MovementPrimitive& p, const DmpTrajectory& demo, double g,
                                RegressionKind kind) {
  RequireTemplate(p, demo, g);
  const DmpConstants& c = p.constants();
  const double tau = p.tau(), y0 = demo.position(0);
  const Eigen::VectorXd f =
      tau * tau * demo.acceleration.array() -
      c.alpha_z * (c.beta_z * (g - demo.position.array()) - tau * demo.velocity.array());
  const Eigen::MatrixXd Phi = p.Features(y0, g);
  if (kind == RegressionKind::kGlobal) return Phi.colPivHouseholderQr().solve(f);
  // s_k ψ_i(x_k) = Φ_ki·Σ_j ψ_j(x_k): undo the normalisation of the features.
  const Eigen::VectorXd x = p.Phase();
  Eigen::VectorXd w(p.weight_count());
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    double numerator = 0.0, denominator = 0.0;
    for (Eigen::Index k = 0; k < x.size(); ++k) {
      const double d = x(k) - p.basis().centres()(i);
      const double psi = std::exp(-p.basis().widths()(i) * d * d);
      const double s = x(k) * (g - y0);
      numerator += s * psi * f(k);
      denominator += s * s * psi;
    }
    w(i) = numerator / denominator;
  }
  return w;
}

void DmpFitOptions::Validate() const { RequireOptionAtLeast("max_iterations", max_iterations, 1); }

DmpFitSummary FitWithCeres(const MovementPrimitive& p, const DmpTrajectory& demo, double goal,
                           const DmpFitOptions& options) {
  options.Validate();
  RequireTemplate(p, demo, goal);
  Eigen::VectorXd w = FitByRegression(p, demo, goal, RegressionKind::kGlobal);
  double tau = p.tau();
  Eigen::VectorXd h = p.basis().widths();
  const Eigen::Index n = p.weight_count();

  auto* cost = new ceres::DynamicAutoDiffCostFunction<TrajectoryResidual, 4>(
      new TrajectoryResidual(p, demo, goal, options.fit_tau, options.fit_widths));
  std::vector<double*> blocks{w.data()};
  cost->AddParameterBlock(static_cast<int>(n));
  if (options.fit_tau) {
    cost->AddParameterBlock(1);
    blocks.push_back(&tau);
  }
  if (options.fit_widths) {
    cost->AddParameterBlock(static_cast<int>(n));
    blocks.push_back(h.data());
  }
  cost->SetNumResiduals(p.steps());
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, blocks);
  if (options.fit_tau) problem.SetParameterLowerBound(&tau, 0, 1e-3 * p.tau());
  if (options.fit_widths) {
    for (int i = 0; i < n; ++i) problem.SetParameterLowerBound(h.data(), i, 1e-6 * h(i));
  }
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = 1e-14;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-14;
  solver.linear_solver_type = ceres::DENSE_QR;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  return {w,
          tau,
          h,
          summary.termination_type == ceres::CONVERGENCE,
          std::sqrt(2.0 * summary.final_cost / p.steps()),
          static_cast<int>(summary.iterations.size()),
          summary.BriefReport()};
}

DmpTrajectory MinimumJerkTemplate(const MovementPrimitive& p, double y0, double g) {
  const int N = p.steps();
  const double tau = p.tau(), d = g - y0;
  DmpTrajectory t{p.dt(), Eigen::VectorXd(N + 1), Eigen::VectorXd(N + 1), Eigen::VectorXd(N + 1)};
  for (int k = 0; k <= N; ++k) {
    const double s = std::min(1.0, k * p.dt() / tau);
    t.position(k) = y0 + d * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    t.velocity(k) = d / tau * 30.0 * s * s * (1.0 - s) * (1.0 - s);
    t.acceleration(k) = d / (tau * tau) * 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
  }
  return t;
}

}  // namespace natgrad
