#include "natgrad/estimators/lstdq_critic.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/QR>
#include <Eigen/SVD>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/math/option_checks.h"

namespace natgrad {
namespace {

// Below this |1 + dᵀA⁻¹z| the Sherman–Morrison step is ill-conditioned: refactorise instead.
constexpr double kMinShermanMorrisonDenominator = 1e-8;
// Rank-one updates of A⁻¹ carry its round-off forward, amplified by κ(A) at every step; below
// this reciprocal condition of the equilibrated A (|R_dd/R_11| of its pivoted QR) they are not
// trusted and every transition refactorises A instead (a backward-stable QR solve). Measured
// on the noise-free cart-pole (docs/learners.md): with rank-one steps down to d·ε, 25 of 100
// NAC runs were turned unstable by the drift; from 1e-12 up to 1e-8 none is.
constexpr double kMinRankOneReciprocalCondition = 1e-12;

}  // namespace

void LstdqOptions::Validate() const {
  RequireOptionIn("gamma", gamma, 0.0, 1.0, Bounds::kOpenBelow);
  RequireOptionIn("lambda", lambda, 0.0, 1.0);
  RequireOptionAtLeast("refresh_interval", refresh_interval, 1);
}

LstdqCritic::LstdqCritic(Eigen::Index value_features, Eigen::Index parameter_count,
                         LstdqOptions options)
    : value_features_(value_features), options_(options) {
  if (value_features < 1 || parameter_count < 1) {
    throw std::invalid_argument("LSTD-Q needs >= 1 value feature and >= 1 policy parameter");
  }
  options.Validate();
  const Eigen::Index d = value_features + parameter_count;
  A_ = A_inverse_ = Eigen::MatrixXd::Zero(d, d);
  b_ = z_ = solution_ = phi_hat_ = difference_ = Ainv_z_ = Eigen::VectorXd::Zero(d);
  dT_Ainv_ = Eigen::RowVectorXd::Zero(d);
}

void LstdqCritic::Update(const Eigen::VectorXd& phi, const Eigen::VectorXd& score, double cost,
                         const Eigen::VectorXd& phi_next) {
  const Eigen::Index d = A_.rows();
  if (phi.size() != value_features_ || phi_next.size() != value_features_ ||
      score.size() != d - value_features_) {
    throw std::invalid_argument("LSTD-Q update: expected " + std::to_string(value_features_) +
                                " value features and " + std::to_string(d - value_features_) +
                                " score entries");
  }
  if (!phi.allFinite() || !score.allFinite() || !phi_next.allFinite() || !std::isfinite(cost)) {
    throw std::invalid_argument("LSTD-Q update: non-finite transition");
  }
  // Step 4.1: φ̂ and the difference d = φ̂ − γφ̃.
  phi_hat_ << phi, score;
  difference_ = phi_hat_;
  difference_.head(value_features_) -= options_.gamma * phi_next;
  // Step 4.2.
  z_ = options_.lambda * z_ + phi_hat_;
  A_.noalias() += z_ * difference_.transpose();
  b_ += cost * z_;
  ++transitions_;
  ++since_restart_;
  // Step 4.3.
  if (since_restart_ < d) return;  // A has rank < d: v and w stay 0
  if (inverse_current_) {
    UpdateInverse();
  } else {
    Factorise();
  }
}

void LstdqCritic::UpdateInverse() {
  Ainv_z_.noalias() = A_inverse_ * z_;
  dT_Ainv_.noalias() = difference_.transpose() * A_inverse_;
  const double denominator = 1.0 + dT_Ainv_.dot(z_);
  // Early inverses come from a barely invertible A; refactorising at every power of two of the
  // transitions since the restart keeps their round-off from propagating (O(d³ log t) in all).
  const bool power_of_two = (since_restart_ & (since_restart_ - 1)) == 0;
  if (std::abs(denominator) < kMinShermanMorrisonDenominator || power_of_two ||
      ++since_refresh_ >= options_.refresh_interval) {
    Factorise();
  } else {
    A_inverse_.noalias() -= (Ainv_z_ / denominator) * dT_Ainv_;
    solution_.noalias() = A_inverse_ * b_;
  }
}

void LstdqCritic::Factorise() {
  // Equilibrate first (rows, then columns, to unit max-norm), so that the rank decision does
  // not depend on the features' scales: A = D_r⁻¹ Â D_c⁻¹, A⁻¹ = D_c Â⁻¹ D_r.
  const Eigen::VectorXd row_scale = A_.cwiseAbs().rowwise().maxCoeff().cwiseInverse();
  const Eigen::MatrixXd row_scaled = row_scale.asDiagonal() * A_;
  const Eigen::VectorXd column_scale =
      row_scaled.cwiseAbs().colwise().maxCoeff().transpose().cwiseInverse();
  since_refresh_ = 0;
  solved_ = inverse_current_ = false;
  solution_.setZero();
  if (!row_scale.allFinite() || !column_scale.allFinite()) return;  // a zero row or column
  // Column-pivoted QR, ÂΠ = QR, reveals the numerical rank: Â counts as singular if some
  // |R_ii| ≤ d·ε·|R_11|.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd>& qr =
      qr_.compute(row_scaled * column_scale.asDiagonal());  // reuses qr_'s storage
  const Eigen::Index d = A_.rows();
  if (qr.rank() < d) return;
  solved_ = true;
  solution_ = column_scale.asDiagonal() * qr.solve(row_scale.asDiagonal() * b_);
  const double reciprocal_condition = std::abs(qr.matrixR()(d - 1, d - 1) / qr.matrixR()(0, 0));
  inverse_current_ = options_.rank_one && reciprocal_condition >= kMinRankOneReciprocalCondition;
  if (inverse_current_) {
    A_inverse_ = column_scale.asDiagonal() * qr.inverse() * row_scale.asDiagonal();
  }
}

void LstdqCritic::Forget(double beta) {
  RequireInClosedInterval("forgetting factor beta", beta, 0.0, 1.0);
  z_ *= beta;
  b_ *= beta;
  A_ *= beta;
  // A and b scale alike, so a solution, if there is one, stays A⁻¹b.
  if (beta == 0.0) {
    solved_ = inverse_current_ = false;
    solution_.setZero();
    since_restart_ = 0;
  } else {
    A_inverse_ /= beta;
  }
}

SolveDiagnostics LstdqCritic::Diagnostics() const {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A_);
  const Eigen::VectorXd& s = svd.singularValues();
  return {.samples = transitions_,
          .condition_number = s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1)
                                                    : std::numeric_limits<double>::infinity(),
          .regularisation = 0.0};
}

}  // namespace natgrad
