#include "natgrad/reference/lq_quantities.h"

#include <stdexcept>
#include <string>
#include <variant>

#include <Eigen/Dense>

#include "natgrad/math/fisher_solve.h"
#include "natgrad/math/matrix_checks.h"

namespace natgrad::reference {
namespace {

constexpr double kSingularPivot = 1e-13;  // relative LDLT pivot below which M is singular

// A closed-loop quantity that overflowed double precision, refused by what it is made of (the
// solvers downstream would blame their own internal matrices).
void RequireNoOverflow(const Eigen::MatrixXd& M, const char* what) {
  if (!M.allFinite()) {
    throw std::invalid_argument(std::string(what) +
                                " overflows double precision (scale the system's states, inputs, "
                                "costs or horizon down)");
  }
}

}  // namespace

ClosedLoop::ClosedLoop(const LinearQuadraticSystem& s, const Eigen::MatrixXd& K) {
  if (K.rows() != s.action_dim() || K.cols() != s.state_dim()) {
    throw std::invalid_argument("policy K must be " + std::to_string(s.action_dim()) + "x" +
                                std::to_string(s.state_dim()) + " to match the system, got " +
                                std::to_string(K.rows()) + "x" + std::to_string(K.cols()));
  }
  A_K = s.A() + s.B() * K;
  stage_cost = s.Q() + K.transpose() * s.R() * K;
  stage_cost = 0.5 * (stage_cost + stage_cost.transpose()).eval();
  initial_moment = s.Sigma0() + s.mu0() * s.mu0().transpose();
  RequireNoOverflow(A_K, "the closed loop A + BK");
  RequireNoOverflow(stage_cost, "the stage cost Q + KᵀRK");
  RequireNoOverflow(initial_moment, "the start state's second moment Sigma0 + mu0 mu0ᵀ");
}

ClosedLoop::ClosedLoop(const LinearQuadraticSystem& s, const Eigen::MatrixXd& K,
                       const Eigen::VectorXd& sigma)
    : ClosedLoop(s, K) {
  if (sigma.size() != s.action_dim()) {
    throw std::invalid_argument("sigma must have " + std::to_string(s.action_dim()) +
                                " entries, got " + std::to_string(sigma.size()));
  }
  const Eigen::VectorXd variance = sigma.cwiseAbs2();
  Sigma = variance.asDiagonal();
  W = s.B() * Sigma * s.B().transpose() + s.SigmaT();
  W = 0.5 * (W + W.transpose()).eval();
  RequireNoOverflow(W, "the step noise B diag(sigma²) Bᵀ + SigmaT");
  exploration_cost = s.R().diagonal().dot(variance);
}

ClosedLoop::ClosedLoop(const LinearQuadraticSystem& s, const ParameterisedGaussianPolicy& policy)
    : ClosedLoop(s, policy.K()) {
  Sigma = policy.Covariance();
  W = s.B() * Sigma * s.B().transpose() + s.SigmaT();
  W = 0.5 * (W + W.transpose()).eval();
  RequireNoOverflow(W, "the step noise B Sigma Bᵀ + SigmaT");
  exploration_cost = s.R().cwiseProduct(Sigma).sum();
}

Eigen::MatrixXd GainSensitivity(const LinearQuadraticSystem& s, const Eigen::MatrixXd& K,
                                const ClosedLoop& loop, const Eigen::MatrixXd& P_next) {
  return 2.0 * (s.R() * K + s.gamma() * s.B().transpose() * P_next * loop.A_K);
}

Eigen::MatrixXd ExplorationSensitivity(const LinearQuadraticSystem& s,
                                       const Eigen::MatrixXd& P_next) {
  const Eigen::MatrixXd G = s.R() + s.gamma() * s.B().transpose() * P_next * s.B();
  return 0.5 * (G + G.transpose());
}

Eigen::VectorXd ThetaGradient(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& dJ_dK,
                              const Eigen::VectorXd& dJ_dsigma2) {
  const Eigen::Index n = policy.state_dim();
  const Eigen::VectorXd sigma = policy.Sigma();
  const Eigen::VectorXd dsigma = policy.SigmaDerivative();
  Eigen::VectorXd g(policy.ParameterCount());
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    g.segment(GaussianLinearPolicy::GainIndex(i, 0, n), n) = dJ_dK.row(i).transpose();
    g(policy.EtaIndex(i)) = dJ_dsigma2(i) * 2.0 * sigma(i) * dsigma(i);
  }
  return g;
}

Eigen::VectorXd SolveFisher(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& M,
                            double count, const Eigen::VectorXd& g) {
  const Eigen::Index n = policy.state_dim();
  const Eigen::VectorXd sigma = policy.Sigma();
  const Eigen::VectorXd dsigma = policy.SigmaDerivative();
  RequireNoOverflow(M, "the Fisher matrix's state second moment");
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
  const double pivot_floor = kSingularPivot * ldlt.vectorD().cwiseAbs().maxCoeff();
  if (ldlt.info() != Eigen::Success || ldlt.vectorD().minCoeff() <= pivot_floor) {
    throw std::invalid_argument(
        "Fisher matrix is singular: the state second moment has "
        "smallest LDLT pivot " +
        FormatNumber(ldlt.vectorD().minCoeff()));
  }
  Eigen::VectorXd d(g.size());
  for (Eigen::Index i = 0; i < policy.action_dim(); ++i) {
    const Eigen::Index k = GaussianLinearPolicy::GainIndex(i, 0, n);
    d.segment(k, n) = sigma(i) * sigma(i) * ldlt.solve(g.segment(k, n));
    if (dsigma(i) == 0.0) {
      throw std::invalid_argument("Fisher matrix is singular in eta_" + std::to_string(i) + " = " +
                                  FormatNumber(policy.eta()(i)) + ": dsigma/deta underflows to 0");
    }
    const double ratio = dsigma(i) / sigma(i);
    d(policy.EtaIndex(i)) =
        g(policy.EtaIndex(i)) / (count * 2.0 * ratio) / ratio;  // no ratio² underflow
  }
  return d;
}

const Eigen::MatrixXd& LqPolicyCoordinates::K() const {
  return std::visit([](const auto& policy) -> const Eigen::MatrixXd& { return policy.K(); },
                    policy_);
}

ClosedLoop LqPolicyCoordinates::Loop(const LinearQuadraticSystem& system) const {
  return std::visit([&](const auto& policy) { return ClosedLoop(system, policy); }, policy_);
}

Eigen::VectorXd LqPolicyCoordinates::Gradient(const Eigen::MatrixXd& dJ_dK,
                                              const Eigen::MatrixXd& dJ_dSigma) const {
  if (const auto* paper = std::get_if<GaussianLinearPolicy>(&policy_)) {
    return ThetaGradient(*paper, dJ_dK, dJ_dSigma.diagonal());
  }
  return std::get<ParameterisedGaussianPolicy>(policy_).ChainGradient(dJ_dK, dJ_dSigma);
}

Eigen::MatrixXd LqPolicyCoordinates::Fisher(const Eigen::MatrixXd& M, double count) const {
  return std::visit([&](const auto& policy) { return policy.StateMomentFisher(M, count); },
                    policy_);
}

Eigen::VectorXd LqPolicyCoordinates::SolveFisher(const Eigen::MatrixXd& M, double count,
                                                 const Eigen::VectorXd& g) const {
  if (const auto* paper = std::get_if<GaussianLinearPolicy>(&policy_)) {
    return reference::SolveFisher(*paper, M, count, g);
  }
  return SolveFisherSystem(Fisher(M, count), g, "the natural gradient");
}

}  // namespace natgrad::reference
