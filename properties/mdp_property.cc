// The paper's identities on generated random MDPs with Gibbs policies: the point
// Fisher Σ_a π∇log π∇log πᵀ is the negative expected Hessian Cov_π(φ) (the second form of
// G = F, state by state), the compatible function approximation (F w = E_{d^π,π}[∇log π·A^π]
// = (1 − γ)∇J, eqs. 13–17) and the score's zero mean, which makes any baseline b(s) drop out.
#include <Eigen/SVD>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/reference/finite_mdp_reference.h"
#include "support/generators.h"

namespace natgrad::properties {
namespace {

constexpr double kIdentityTolerance = 1e-9;  // sparse LU and O(S·A·k²) sums of O(1) terms

RC_GTEST_PROP(FiniteMdp, PointFisherIsTheNegativeExpectedHessian, ()) {
  // −∇² log π(a|s) = Cov_π(φ(s, ·)) for a Gibbs policy, whatever a: so E_π[−∇² log π] equals
  // Σ_a π ∇log π∇log πᵀ state by state.
  const verify::MdpCase r = *GenRandomMdp();
  const GibbsPolicy& pi = r.policy;
  for (Eigen::Index s = 0; s < r.mdp.state_count(); ++s) {
    const Eigen::VectorXd p = pi.Probabilities(s);
    const Eigen::MatrixXd scores = pi.Scores(s);
    const Eigen::MatrixXd fisher = scores * p.asDiagonal() * scores.transpose();
    Eigen::MatrixXd phi(pi.ParameterCount(), p.size());
    for (Eigen::Index a = 0; a < p.size(); ++a) phi.col(a) = scores.col(a) - scores.col(0);
    // Cov_π(φ) = Cov_π(∇log π) (they differ by a per-state constant); with mean 0 it is F.
    const Eigen::VectorXd mean = phi * p;
    const Eigen::MatrixXd covariance =
        phi * p.asDiagonal() * phi.transpose() - mean * mean.transpose();
    RC_ASSERT((fisher - covariance).norm() <= kIdentityTolerance * std::max(1.0, fisher.norm()));
  }
}

RC_GTEST_PROP(FiniteMdp, CompatibleWeightsProjectTheAdvantage, ()) {
  const verify::MdpCase r = *GenRandomMdp();
  const reference::FiniteMdpReference ref(r.mdp, r.policy);
  Eigen::VectorXd projection = Eigen::VectorXd::Zero(r.policy.ParameterCount());
  for (Eigen::Index s = 0; s < r.mdp.state_count(); ++s) {
    const Eigen::VectorXd p = r.policy.Probabilities(s);
    const Eigen::MatrixXd scores = r.policy.Scores(s);
    RC_ASSERT((scores * p).norm() <= kIdentityTolerance * std::max(1.0, scores.norm()));
    for (Eigen::Index a = 0; a < p.size(); ++a) {
      projection +=
          ref.StateDistribution()(s) * p(a) * (ref.Q()(s, a) - ref.V()(s)) * scores.col(a);
    }
  }
  const Eigen::VectorXd scaled = (1.0 - r.mdp.gamma()) * ref.Gradient();
  const double scale = std::max(1.0, scaled.norm());
  RC_ASSERT((projection - scaled).norm() <= kIdentityTolerance * scale);
  // F w = (1 − γ)∇J where F is invertible (features that vary across actions).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(ref.Fisher());
  if (svd.singularValues().minCoeff() > 1e-6 * svd.singularValues().maxCoeff()) {
    RC_ASSERT((ref.Fisher() * ref.CompatibleWeights() - scaled).norm() <= 1e-7 * scale);
  }
}

}  // namespace
}  // namespace natgrad::properties
