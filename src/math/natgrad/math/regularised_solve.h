// The least-squares solve shared by the estimators, with the singular case made explicit:
// an SVD gives the condition number κ = s_max/s_min; if κ > kMaxCondition (or s_min = 0), the
// solve is Tikhonov-regularised, x = Σ_i s_i/(s_i² + λ²)·(u_iᵀb)·v_i with
// λ = s_max/√kMaxCondition, and λ is reported. An estimator never returns NaN silently:
// non-finite input is refused.
#ifndef NATGRAD_MATH_REGULARISED_SOLVE_H_
#define NATGRAD_MATH_REGULARISED_SOLVE_H_

#include <Eigen/Core>

namespace natgrad {

inline constexpr double kMaxCondition = 1e12;  // beyond it a solve loses > 12 of 16 digits

struct SolveDiagnostics {
  Eigen::Index samples = 0;       // episodes or transitions behind the system
  double condition_number = 0.0;  // κ of the matrix that was solved (∞ if singular)
  double regularisation = 0.0;    // λ of the Tikhonov term, 0 if none was needed
};

struct RegularisedSolution {
  Eigen::VectorXd x;
  double condition_number;
  double regularisation;
};

// Solves A x = b (A square) or min ‖Ax − b‖ (A tall) by the rule above.
// @throws std::invalid_argument if shapes disagree or an entry is not finite.
RegularisedSolution RegularisedSolve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b);

}  // namespace natgrad

#endif  // NATGRAD_MATH_REGULARISED_SOLVE_H_
