// The advantage A_t(x, u) = Q_t(x, u) − V_t(x) of a Gaussian linear policy on an LQ system over
// a finite horizon, t = 0 … N (costs c_0 … c_N, any γ ∈ (0, 1]): with e = u − Kx and the
// cost-to-go P_t of FiniteHorizonLqReference (P_{N+1} = 0),
//
//   Q_t(x, u) = c(x, u) + γ E[V_{t+1}(Ax + Bu + w)],   V_t(x) = E_{u~π}[Q_t(x, u)],
//   A_t(x, u) = 2eᵀN_t x + eᵀM_t e − tr(M_tΣ),
//   N_t = RK + γBᵀP_{t+1}A_K,   M_t = R + γBᵀP_{t+1}B
//
// (the part of Q_t that depends on the action's deviation e; the state's terms and the noise's
// constants cancel). E_{u~π}[A_t(x, u)] = 0 for every x, and the policy gradient theorem gives
// ∇J_N = E[Σ_t γ^t ∇log π(u_t|x_t) A_t(x_t, u_t)]: the statistic the harness's value control
// is built on (verify/problem.h).
#ifndef NATGRAD_REFERENCE_FINITE_HORIZON_LQ_ADVANTAGES_H_
#define NATGRAD_REFERENCE_FINITE_HORIZON_LQ_ADVANTAGES_H_

#include <vector>

#include <Eigen/Core>

#include "natgrad/model/linear_quadratic_system.h"
#include "natgrad/reference/lq_quantities.h"

namespace natgrad::reference {

class FiniteHorizonLqAdvantages {
 public:
  // Holds N_t, M_t and tr(M_tΣ) for t = 0 … N: (N + 1)(mn + m² + 1) numbers.
  // @throws std::invalid_argument if N < 0, the policy does not fit the system, or the tables
  //   would exceed `memory` bytes (kDefaultMemory, 64 MiB, by default).
  FiniteHorizonLqAdvantages(const LinearQuadraticSystem& system, const LqPolicyCoordinates& policy,
                            int horizon, double memory = kDefaultMemory);
  static constexpr double kDefaultMemory = 64.0 * 1024 * 1024;
  // Whether the tables of N steps of `system` fit in `memory` bytes.
  static bool Fits(const LinearQuadraticSystem& system, int horizon,
                   double memory = kDefaultMemory);

  int horizon() const { return static_cast<int>(gain_terms_.size()) - 1; }
  // A_t(x, u). @throws std::invalid_argument if t is outside [0, N] or x, u have the wrong size.
  double operator()(int t, const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;

 private:
  Eigen::MatrixXd K_;
  std::vector<Eigen::MatrixXd> gain_terms_;         // N_t
  std::vector<Eigen::MatrixXd> exploration_terms_;  // M_t
  std::vector<double> mean_terms_;                  // tr(M_tΣ)
};

}  // namespace natgrad::reference

#endif  // NATGRAD_REFERENCE_FINITE_HORIZON_LQ_ADVANTAGES_H_
