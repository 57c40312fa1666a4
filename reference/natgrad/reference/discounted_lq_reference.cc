#include "natgrad/reference/discounted_lq_reference.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/stein_equation.h"

namespace natgrad::reference {
namespace {

// √γ·ρ(A_K), after checking that the infinite-horizon discounted cost can exist.
double RequireDiscountedCostExists(const LinearQuadraticSystem& s, const ClosedLoop& loop) {
  if (!(s.gamma() < 1.0)) {
    throw std::invalid_argument("the infinite-horizon J(theta) needs gamma < 1, got gamma = " +
                                FormatNumber(s.gamma()) + " (use a finite horizon)");
  }
  const double rho = SpectralRadius(loop.A_K);
  const double radius = std::sqrt(s.gamma()) * rho;
  if (!(radius < 1.0)) {
    throw std::invalid_argument(
        "J(theta) does not exist: spectral radius rho(A+BK) = " + FormatNumber(rho) +
        " must be below 1/sqrt(gamma) = " + FormatNumber(1.0 / std::sqrt(s.gamma())) +
        " (rule: sqrt(gamma)*rho(A+BK) < 1)");
  }
  return radius;
}

struct Value {
  SteinSolution P;  // P = Q + KᵀRK + γA_KᵀPA_K
  double c;         // (tr(RΣ_σ) + γ tr(PW))/(1 − γ)
};

Value SolveValue(const LinearQuadraticSystem& s, const ClosedLoop& loop) {
  const double g = s.gamma();
  SteinSolution P = SolveStein(std::sqrt(g) * loop.A_K.transpose(), loop.stage_cost);
  const double c = (loop.exploration_cost + g * (P.X.cwiseProduct(loop.W)).sum()) / (1.0 - g);
  return {std::move(P), c};
}

double CostFromValue(const ClosedLoop& loop, const Value& value) {
  return value.P.X.cwiseProduct(loop.initial_moment).sum() + value.c;
}

}  // namespace

DiscountedLqReference::DiscountedLqReference(const LinearQuadraticSystem& system,
                                             LqPolicyCoordinates policy)
    : system_(system),
      policy_(std::move(policy)),
      loop_(policy_.Loop(system)),
      gamma_(system.gamma()) {
  discounted_radius_ = RequireDiscountedCostExists(system_, loop_);
  Value value = SolveValue(system_, loop_);
  J_ = CostFromValue(loop_, value);
  c_ = value.c;
  value_residual_ = value.P.relative_residual;
  P_ = std::move(value.P.X);

  const SteinSolution S = SolveStein(std::sqrt(gamma_) * loop_.A_K,
                                     loop_.initial_moment + gamma_ / (1.0 - gamma_) * loop_.W);
  S_ = S.X;
  moment_residual_ = S.relative_residual;

  const Eigen::MatrixXd dJ_dK = GainSensitivity(system_, policy_.K(), loop_, P_) * S_;
  const Eigen::MatrixXd dJ_dSigma = ExplorationSensitivity(system_, P_) / (1.0 - gamma_);
  gradient_ = policy_.Gradient(dJ_dK, dJ_dSigma);
  fisher_ = policy_.Fisher(StateSecondMoment(), 1.0);
}

Eigen::VectorXd DiscountedLqReference::NaturalGradient() const {
  return policy_.SolveFisher(StateSecondMoment(), 1.0, gradient_);
}

Eigen::VectorXd DiscountedLqReference::CompatibleWeights() const {
  return (1.0 - gamma_) * NaturalGradient();
}

double DiscountedLqReference::V(const Eigen::VectorXd& x) const {
  RequireLength("x", x.size(), P_.rows());
  return x.dot(P_ * x) + c_;
}

double DiscountedLqReference::Q(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  // Q^π(x,u) = c(x,u) + γ E[V(Ax + Bu + w)] = c(x,u) + γ(mᵀPm + tr(PΣ_T) + c), m = Ax + Bu.
  const Eigen::VectorXd next_mean = system_.A() * x + system_.B() * u;
  return system_.Cost(x, u) + gamma_ * (V(next_mean) + P_.cwiseProduct(system_.SigmaT()).sum());
}

double DiscountedLqReference::A(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return Q(x, u) - V(x);
}

Eigen::VectorXd DiscountedLqReference::StateMean() const {
  const Eigen::Index n = system_.state_dim();
  return (1.0 - gamma_) *
         (Eigen::MatrixXd::Identity(n, n) - gamma_ * loop_.A_K).partialPivLu().solve(system_.mu0());
}

double DiscountedCost(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
                      const Eigen::VectorXd& sigma) {
  const ClosedLoop loop(system, K, sigma);
  RequireDiscountedCostExists(system, loop);
  return CostFromValue(loop, SolveValue(system, loop));
}

}  // namespace natgrad::reference
