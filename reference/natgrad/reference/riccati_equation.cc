#include "natgrad/reference/riccati_equation.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "natgrad/math/stein_equation.h"

extern "C" {
// LAPACK: ordered real generalised Schur decomposition (column-major, Fortran calling
// convention with hidden string lengths).
using LapackSelect = int (*)(const double*, const double*, const double*);
void dgges_(const char* jobvsl, const char* jobvsr, const char* sort, LapackSelect selctg,
            const int* n, double* a, const int* lda, double* b, const int* ldb, int* sdim,
            double* alphar, double* alphai, double* beta, double* vsl, const int* ldvsl,
            double* vsr, const int* ldvsr, double* work, const int* lwork, int* bwork, int* info,
            std::size_t, std::size_t, std::size_t);
// LAPACK: balancing of a matrix pencil by diagonal row and column scalings.
void dggbal_(const char* job, const int* n, double* a, const int* lda, double* b, const int* ldb,
             int* ilo, int* ihi, double* lscale, double* rscale, double* work, int* info,
             std::size_t);
}

namespace natgrad::reference {
namespace {

constexpr int kMaxNewtonSteps = 8;

// Selects the generalised eigenvalues λ = (αr + iαi)/β inside the unit circle.
int InsideUnitCircle(const double* alphar, const double* alphai, const double* beta) {
  return std::hypot(*alphar, *alphai) < std::abs(*beta) ? 1 : 0;
}

// The gain K = −γ(R + γBᵀPB)⁻¹BᵀPA of a value matrix P.
Eigen::MatrixXd GreedyGain(const LinearQuadraticSystem& s, const Eigen::MatrixXd& P) {
  const double g = s.gamma();
  const Eigen::MatrixXd H = s.R() + g * s.B().transpose() * P * s.B();
  return -g * H.ldlt().solve(s.B().transpose() * P * s.A());
}

// The nearest power of two to x > 0: scaling by it is exact.
double PowerOfTwoNear(double x) { return std::exp2(std::round(std::log2(x))); }

Eigen::MatrixXd SchurSolution(const LinearQuadraticSystem& s) {
  const int n = static_cast<int>(s.state_dim());
  const double root_gamma = std::sqrt(s.gamma());
  const Eigen::MatrixXd Ahat = root_gamma * s.A();
  const Eigen::MatrixXd Bhat = root_gamma * s.B();
  const Eigen::MatrixXd G = Bhat * s.R().ldlt().solve(Bhat.transpose());
  // Cost balancing: P(Q/α, R/α) = P(Q, R)/α, so solve with ‖Q/α‖ = ‖αG‖; the solution is
  // then the same whatever common scale the costs come in.
  const double alpha = s.Q().norm() > 0.0 && G.norm() > 0.0
                           ? PowerOfTwoNear(std::sqrt(s.Q().norm() / G.norm()))
                           : 1.0;

  const int two_n = 2 * n;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(two_n, two_n);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(two_n, two_n);
  M.topLeftCorner(n, n) = Ahat;
  M.bottomLeftCorner(n, n) = -s.Q() / alpha;
  M.bottomRightCorner(n, n).setIdentity();
  L.topLeftCorner(n, n).setIdentity();
  L.topRightCorner(n, n) = alpha * G;
  L.bottomRightCorner(n, n) = Ahat.transpose();

  // Pencil balancing (Ward 1981): diagonal D_l, D_r with D_l(M − λL)D_r of even row and
  // column norms; the right deflating subspace of the original is D_r times the balanced one.
  int ilo = 0, ihi = 0, info_balance = 0;
  std::vector<double> lscale(two_n), rscale(two_n), balance_work(6 * two_n);
  dggbal_("S", &two_n, M.data(), &two_n, L.data(), &two_n, &ilo, &ihi, lscale.data(), rscale.data(),
          balance_work.data(), &info_balance, 1);

  int sdim = 0, info = 0, lwork = -1;
  std::vector<double> alphar(two_n), alphai(two_n), beta(two_n);
  std::vector<int> bwork(two_n);
  Eigen::MatrixXd VSL(two_n, two_n), VSR(two_n, two_n);
  double work_query = 0.0;
  const auto call = [&](double* work) {
    dgges_("N", "V", "S", &InsideUnitCircle, &two_n, M.data(), &two_n, L.data(), &two_n, &sdim,
           alphar.data(), alphai.data(), beta.data(), VSL.data(), &two_n, VSR.data(), &two_n, work,
           &lwork, bwork.data(), &info, 1, 1, 1);
  };
  call(&work_query);
  lwork = static_cast<int>(work_query);
  std::vector<double> work(static_cast<std::size_t>(std::max(lwork, 1)));
  call(work.data());
  if (info != 0 && info != two_n + 2) {
    throw std::invalid_argument(
        "Riccati: the generalised Schur decomposition failed (dgges "
        "info = " +
        std::to_string(info) + ")");
  }
  if (sdim != n) {
    throw std::invalid_argument(
        "Riccati: (sqrt(gamma)·A, sqrt(gamma)·B) has no stabilising solution: the symplectic "
        "pencil has " +
        std::to_string(sdim) + " eigenvalues inside the unit circle, needs " + std::to_string(n) +
        " (an unstabilisable or undetectable mode on or outside it)");
  }
  const Eigen::MatrixXd U =
      Eigen::Map<const Eigen::VectorXd>(rscale.data(), two_n).asDiagonal() * VSR.leftCols(n);
  const Eigen::MatrixXd U1 = U.topRows(n);
  const Eigen::MatrixXd U2 = U.bottomRows(n);
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(U1.transpose());
  if (!lu.isInvertible()) {
    throw std::invalid_argument(
        "Riccati: the stable deflating subspace is not a graph "
        "(U1 singular), no stabilising solution");
  }
  // P = U₂U₁⁻¹, i.e. U₁ᵀPᵀ = U₂ᵀ.
  const Eigen::MatrixXd P = alpha * lu.solve(U2.transpose()).transpose();
  return 0.5 * (P + P.transpose());
}

}  // namespace

Eigen::MatrixXd DiscountedRiccatiResidual(const LinearQuadraticSystem& s,
                                          const Eigen::MatrixXd& P) {
  const double g = s.gamma();
  const Eigen::MatrixXd BtPA = s.B().transpose() * P * s.A();
  const Eigen::MatrixXd H = s.R() + g * s.B().transpose() * P * s.B();
  return s.Q() + g * s.A().transpose() * P * s.A() -
         g * g * BtPA.transpose() * H.ldlt().solve(BtPA) - P;
}

namespace {

struct Candidate {
  Eigen::MatrixXd P, K;
  double residual;  // ‖Ric(P) − P‖_F/‖P‖_F, +∞ before the first value matrix
};

double RelativeResidual(const LinearQuadraticSystem& s, const Eigen::MatrixXd& P) {
  return DiscountedRiccatiResidual(s, P).norm() / std::max(P.norm(), 1e-300);
}

// Newton's method on the Riccati equation (Hewer 1971; Kleinman): P ← the value matrix of the
// gain K, a Stein solve for its closed loop, then K ← the greedy gain of P. From a stabilising
// gain every iterate stabilises and P falls monotonically to the solution; quadratic near it.
// Keeps the iterate of least residual and stops once that is acceptable and the next does not
// improve on it, or when a gain does not stabilise (round-off, far from the solution).
Candidate Newton(const LinearQuadraticSystem& s, Candidate best, int max_steps) {
  const double root_gamma = std::sqrt(s.gamma());
  Eigen::MatrixXd K = best.K;
  for (int step = 0; step < max_steps; ++step) {
    const Eigen::MatrixXd closed_loop = root_gamma * (s.A() + s.B() * K);
    if (!(SpectralRadius(closed_loop) < 1.0)) break;
    const Eigen::MatrixXd stage = s.Q() + K.transpose() * s.R() * K;
    Eigen::MatrixXd next = SolveStein(closed_loop.transpose(), 0.5 * (stage + stage.transpose())).X;
    const double next_residual = RelativeResidual(s, next);
    K = GreedyGain(s, next);
    if (next_residual < best.residual) {
      best = {std::move(next), K, next_residual};
    } else if (best.residual <= kMaxRelativeResidual) {
      break;
    }
  }
  return best;
}

// A gain that stabilises (√γA, √γB), to start Newton's method where the Schur method failed:
// zero if √γA is stable; else the optimal gain of the same dynamics with costs Q = I and
// R = ‖B‖²I, which the Schur method solves whatever scale the costs of `s` had.
std::optional<Eigen::MatrixXd> StabilisingGain(const LinearQuadraticSystem& s) {
  const Eigen::Index n = s.state_dim(), m = s.action_dim();
  if (SpectralRadius(std::sqrt(s.gamma()) * s.A()) < 1.0) return Eigen::MatrixXd::Zero(m, n);
  const double b = s.B().squaredNorm();
  try {
    const LinearQuadraticSystem unit_costs(s.A(), s.B(), Eigen::MatrixXd::Identity(n, n),
                                           (b > 0.0 ? b : 1.0) * Eigen::MatrixXd::Identity(m, m),
                                           s.Sigma0(), s.SigmaT(), s.mu0(), s.gamma());
    return GreedyGain(unit_costs, SchurSolution(unit_costs));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

constexpr int kMaxNewtonStepsFromAGain = 200;

}  // namespace

RiccatiSolution SolveDiscountedRiccati(const LinearQuadraticSystem& s) {
  std::string schur_failure;
  Candidate best{Eigen::MatrixXd(), Eigen::MatrixXd(), std::numeric_limits<double>::infinity()};
  try {
    Eigen::MatrixXd P = SchurSolution(s);
    Eigen::MatrixXd K = GreedyGain(s, P);
    const double residual = RelativeResidual(s, P);
    best = Newton(s, {std::move(P), std::move(K), residual}, kMaxNewtonSteps);
  } catch (const std::invalid_argument& e) {
    schur_failure = e.what();
  }
  // Costs or dynamics at extreme scales (R = 1e-152, A·1e-150, γ = 5e-324) can defeat the
  // pencil; Newton's method from a stabilising gain does not depend on it.
  if (!(best.residual <= kMaxRelativeResidual)) {
    if (const std::optional<Eigen::MatrixXd> K = StabilisingGain(s)) {
      const Candidate newton =
          Newton(s, {Eigen::MatrixXd(), *K, best.residual}, kMaxNewtonStepsFromAGain);
      if (newton.residual < best.residual) best = newton;
    }
  }
  if (!(best.residual <= kMaxRelativeResidual)) {
    if (!schur_failure.empty()) throw std::invalid_argument(schur_failure);
    throw std::invalid_argument(
        "Riccati: the best solution found has relative residual " + std::to_string(best.residual) +
        " > " + std::to_string(kMaxRelativeResidual) +
        " (the problem is too ill-conditioned for double precision; rescale its states or "
        "inputs)");
  }
  const double radius = SpectralRadius(std::sqrt(s.gamma()) * (s.A() + s.B() * best.K));
  return {std::move(best.P), std::move(best.K), radius, best.residual};
}

}  // namespace natgrad::reference
