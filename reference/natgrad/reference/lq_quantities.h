// Building blocks shared by the infinite- and finite-horizon LQ references
// (docs/derivations.md). With u ~ N(Kx, Σ) the closed loop is x' = A_K x + noise with
//
//   A_K = A + BK,   W = BΣBᵀ + Σ_T,   E[c | x] = xᵀ(Q + KᵀRK)x + tr(RΣ),
//
// Σ = diag(σ²) for natgrad's own policy. The references work in the policy's own terms (K, Σ)
// and reach θ through LqPolicyCoordinates.
#ifndef NATGRAD_REFERENCE_LQ_QUANTITIES_H_
#define NATGRAD_REFERENCE_LQ_QUANTITIES_H_

#include <utility>

#include <Eigen/Core>

#include "natgrad/model/any_gaussian_linear_policy.h"
#include "natgrad/model/linear_quadratic_system.h"

namespace natgrad::reference {

// A gain K and exploration (σ, Σ = diag(σ²); or a full Σ) in the system's terms.
// @throws std::invalid_argument if K is not m×n for the system's n states and m actions, or σ
//   does not have m entries (Σ is not m×m).
struct ClosedLoop {
  ClosedLoop(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
             const Eigen::VectorXd& sigma);
  ClosedLoop(const LinearQuadraticSystem& system, const GaussianLinearPolicy& policy)
      : ClosedLoop(system, policy.K(), policy.Sigma()) {}
  ClosedLoop(const LinearQuadraticSystem& system, const ParameterisedGaussianPolicy& policy);

  Eigen::MatrixXd A_K;             // A + BK
  Eigen::MatrixXd stage_cost;      // Q + KᵀRK
  Eigen::MatrixXd Sigma;           // Σ, the action noise's covariance
  Eigen::MatrixXd W;               // BΣBᵀ + Σ_T
  Eigen::MatrixXd initial_moment;  // E[x_0 x_0ᵀ] = Σ_0 + μ_0μ_0ᵀ
  double exploration_cost = 0.0;   // tr(RΣ)

  // X_{t+1} = A_K X_t A_Kᵀ + W, the state's next second moment.
  Eigen::MatrixXd NextMoment(const Eigen::MatrixXd& X) const {
    return A_K * X * A_K.transpose() + W;
  }
  // P_t = Q + KᵀRK + γA_KᵀP_{t+1}A_K, the cost-to-go's matrix one step earlier (symmetrised).
  Eigen::MatrixXd CostToGo(const Eigen::MatrixXd& P_next, double gamma) const {
    const Eigen::MatrixXd P = stage_cost + gamma * A_K.transpose() * P_next * A_K;
    return 0.5 * (P + P.transpose());
  }
  // E[c_t] = tr((Q + KᵀRK) X_t) + tr(RΣ) for X_t = E[x_t x_tᵀ].
  double ExpectedCost(const Eigen::MatrixXd& X) const {
    return stage_cost.cwiseProduct(X).sum() + exploration_cost;
  }

 private:
  ClosedLoop(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K);  // A_K, costs, X_0
};

// ∂/∂K of E[c(x,u) + γ x'ᵀP'x' | x] = 2(RK + γBᵀP'A_K) x xᵀ: the factor 2(RK + γBᵀP'A_K).
Eigen::MatrixXd GainSensitivity(const LinearQuadraticSystem& system, const Eigen::MatrixXd& K,
                                const ClosedLoop& loop, const Eigen::MatrixXd& P_next);
// ∂/∂Σ of the same expectation: R + γBᵀP'B (its diagonal the ∂/∂σ_i² of a diagonal Σ).
Eigen::MatrixXd ExplorationSensitivity(const LinearQuadraticSystem& system,
                                       const Eigen::MatrixXd& P_next);

// Chain rule to θ = [vec K; η]: ∂J/∂K_ij as given, ∂J/∂η_i = ∂J/∂σ_i² · 2σ_iσ_i'.
Eigen::VectorXd ThetaGradient(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& dJ_dK,
                              const Eigen::VectorXd& dJ_dsigma2);

// Solves F d = g for the block-diagonal F = policy.StateMomentFisher(M, count) (M symmetric
// positive semi-definite): rows of K by an LDLT of M, η in closed form.
// @throws std::invalid_argument if M is singular on g's K-part or σ_i' underflows to 0 (the
//   Fisher matrix is then singular; the message names the block and η_i).
Eigen::VectorXd SolveFisher(const GaussianLinearPolicy& policy, const Eigen::MatrixXd& M,
                            double count, const Eigen::VectorXd& g);

// θ's view of what the references compute in the policy's own terms — J's derivatives
// ∂J/∂K and ∂J/∂Σ, state moments M with their weight — for natgrad's own policy by its block
// formulas above (bit for bit what they always gave), for any other parameterisation by the
// chain rule of ParameterisedGaussianPolicy. Implicit from either policy.
class LqPolicyCoordinates {
 public:
  LqPolicyCoordinates(const GaussianLinearPolicy& policy) : policy_(policy) {}         // NOLINT
  LqPolicyCoordinates(const ParameterisedGaussianPolicy& policy) : policy_(policy) {}  // NOLINT
  LqPolicyCoordinates(AnyGaussianLinearPolicy policy) : policy_(std::move(policy)) {}  // NOLINT

  const Eigen::MatrixXd& K() const;
  ClosedLoop Loop(const LinearQuadraticSystem& system) const;
  Eigen::VectorXd Gradient(const Eigen::MatrixXd& dJ_dK, const Eigen::MatrixXd& dJ_dSigma) const;
  Eigen::MatrixXd Fisher(const Eigen::MatrixXd& M, double count) const;
  // Fisher(M, count)⁻¹g. @throws std::invalid_argument if that matrix is singular.
  Eigen::VectorXd SolveFisher(const Eigen::MatrixXd& M, double count,
                              const Eigen::VectorXd& g) const;

 private:
  AnyGaussianLinearPolicy policy_;
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_LQ_QUANTITIES_H_
