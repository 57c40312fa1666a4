#include "natgrad/dmp/movement_primitive.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natgrad/math/matrix_checks.h"

namespace natgrad {

MovementPrimitive::MovementPrimitive(DmpConstants constants, GaussianBasis basis, double tau,
                                     double dt, int steps, DmpIntegrator integrator)
    : constants_(constants),
      basis_(std::move(basis)),
      tau_(tau),
      dt_(dt),
      steps_(steps),
      integrator_(integrator) {
  RequirePositive("DMP constant alpha_z", constants_.alpha_z);
  RequirePositive("DMP constant beta_z", constants_.beta_z);
  RequirePositive("DMP constant alpha_x", constants_.alpha_x);
  RequirePositive("movement duration tau", tau_);
  RequirePositive("DMP time step dt", dt_);
  if (steps_ < 1) {
    throw std::invalid_argument("a movement primitive needs >= 1 step, got " +
                                std::to_string(steps_));
  }
}

Eigen::VectorXd MovementPrimitive::Phase() const {
  Eigen::VectorXd x(steps_ + 1);
  for (int k = 0; k <= steps_; ++k) {
    x(k) = integrator_ == DmpIntegrator::kSemiImplicitEuler
               ? std::exp(-constants_.alpha_x * k * dt_ / tau_)
               : ForcingPhase(constants_, integrator_, tau_, dt_, k, steps_);
  }
  return x;
}

Eigen::MatrixXd MovementPrimitive::Features(double y0, double g) const {
  const Eigen::VectorXd x = Phase();
  Eigen::MatrixXd Phi(steps_ + 1, weight_count());
  for (int k = 0; k <= steps_; ++k) Phi.row(k) = (g - y0) * basis_.Features(x(k)).transpose();
  return Phi;
}

DmpTrajectory MovementPrimitive::Rollout(double y0, double g,
                                         const Eigen::VectorXd& weights) const {
  RequireShape("DMP weights", weights, weight_count(), 1);
  return RolloutForcing(y0, g, Features(y0, g) * weights);
}

DmpTrajectory MovementPrimitive::RolloutForcing(double y0, double g,
                                                const Eigen::VectorXd& forcing) const {
  RequireShape("DMP forcing sequence", forcing, steps_ + 1, 1);
  RequireFinite("DMP forcing sequence", forcing);
  const DmpConstants& c = constants_;
  DmpTrajectory out{dt_, Eigen::VectorXd(steps_ + 1), Eigen::VectorXd(steps_ + 1),
                    Eigen::VectorXd(steps_ + 1)};
  Eigen::VectorXd z_state(steps_ + 1);
  IntegratePositions(c, integrator_, tau_, dt_, y0, g, forcing.data(), steps_, out.position.data(),
                     z_state.data());
  // Semi-implicit Euler: z_k = τ(y_k − y_{k−1})/dt from its position step; the exact hold
  // carries z. q̈_d = ż/τ from the ODE.
  const bool euler = integrator_ == DmpIntegrator::kSemiImplicitEuler;
  double z = 0.0;
  for (int k = 0; k <= steps_; ++k) {
    if (k > 0) z = euler ? tau_ * (out.position(k) - out.position(k - 1)) / dt_ : z_state(k);
    out.velocity(k) = z / tau_;
    out.acceleration(k) =
        (c.alpha_z * (c.beta_z * (g - out.position(k)) - z) + forcing(k)) / (tau_ * tau_);
  }
  return out;
}

Eigen::Matrix2d MovementPrimitive::TransitionMatrix() const {
  const std::array<double, 6> m = StepMatrices(constants_, integrator_, tau_, dt_);
  Eigen::Matrix2d A;
  A << m[0], m[1], m[2], m[3];
  return A;
}

Eigen::Vector2d MovementPrimitive::InputMatrix() const {
  const std::array<double, 6> m = StepMatrices(constants_, integrator_, tau_, dt_);
  return {m[4], m[5]};
}

}  // namespace natgrad
