#include "natgrad/model/mdp_policy.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "natgrad/math/matrix_checks.h"
#include "natgrad/model/finite_mdp.h"

namespace natgrad {

Eigen::VectorXd MdpPolicy::Score(Eigen::Index state, Eigen::Index action) const {
  return Scores(state).col(action);
}

void RequireDistribution(const Eigen::VectorXd& pi, Eigen::Index actions, Eigen::Index state) {
  if (pi.size() != actions || !pi.allFinite() || pi.minCoeff() < 0.0 ||
      std::abs(pi.sum() - 1.0) > kProbabilitySumTolerance) {
    throw std::invalid_argument("pi(.|s) at state " + std::to_string(state) +
                                " must be A = " + std::to_string(actions) +
                                " numbers >= 0 that sum to 1, got " + FormatMatrix(pi.transpose()));
  }
}

namespace {

class RestrictedMdpPolicy final : public MdpPolicy {
 public:
  RestrictedMdpPolicy(std::shared_ptr<const MdpPolicy> policy, std::vector<Eigen::Index> free)
      : policy_(std::move(policy)), free_(std::move(free)) {}

  Eigen::Index state_count() const override { return policy_->state_count(); }
  Eigen::Index action_count() const override { return policy_->action_count(); }
  Eigen::Index ParameterCount() const override { return static_cast<Eigen::Index>(free_.size()); }
  Eigen::VectorXd Probabilities(Eigen::Index state) const override {
    return policy_->Probabilities(state);
  }
  Eigen::MatrixXd Scores(Eigen::Index state) const override {
    return policy_->Scores(state)(free_, Eigen::placeholders::all);
  }

 private:
  std::shared_ptr<const MdpPolicy> policy_;
  std::vector<Eigen::Index> free_;
};

}  // namespace

std::shared_ptr<const MdpPolicy> Restricted(std::shared_ptr<const MdpPolicy> policy,
                                            std::vector<Eigen::Index> free) {
  if (!policy) throw std::invalid_argument("restricting a policy needs a policy, got null");
  if (free.empty()) throw std::invalid_argument("a restricted policy needs >= 1 free parameter");
  RequireFreeIndices(free, policy->ParameterCount());
  return std::make_shared<const RestrictedMdpPolicy>(std::move(policy), std::move(free));
}

void RequirePolicyFits(const FiniteMdp& mdp, const MdpPolicy& policy) {
  if (policy.state_count() != mdp.state_count() || policy.action_count() != mdp.action_count()) {
    throw std::invalid_argument("policy has " + std::to_string(policy.state_count()) +
                                " states and " + std::to_string(policy.action_count()) +
                                " actions, the MDP " + std::to_string(mdp.state_count()) + " and " +
                                std::to_string(mdp.action_count()));
  }
}

}  // namespace natgrad
