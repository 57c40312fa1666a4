// How to check an estimator of your own with natgrad's harness: write it as a function from a
// batch of episodes to a gradient estimate, choose an LQ problem, and call CheckUnbiased.
// Built and run by the test suite (ctest -R custom_estimator_example); exits 0 if the
// estimator passes and the deliberately broken one is caught.
#include <iostream>
#include <vector>

#include "natgrad/verify/check_unbiased.h"
#include "natgrad/verify/random_lq_problem.h"

namespace {

// A user's estimator: plain REINFORCE, ∇J_N ≈ mean over episodes of (Σ_t ∇log π_t)·R.
Eigen::VectorXd MyReinforce(const std::vector<natgrad::Episode>& episodes,
                            const natgrad::GaussianLinearPolicy& policy, double gamma) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(policy.ParameterCount());
  for (const natgrad::Episode& e : episodes) {
    Eigen::VectorXd score_sum = Eigen::VectorXd::Zero(policy.ParameterCount());
    double discounted_cost = 0.0, discount = 1.0;
    for (std::size_t t = 0; t < e.costs.size(); ++t, discount *= gamma) {
      score_sum += policy.Score(e.states[t], e.actions[t]);
      discounted_cost += discount * e.costs[t];
    }
    g += score_sum * discounted_cost;
  }
  return g / static_cast<double>(episodes.size());
}

}  // namespace

int main() {
  // A random stable 3-state, 1-action LQ problem with γ = 0.9 and episodes of N = 10. (On the
  // cart-pole, plain REINFORCE is so noisy that 200 batches cannot see a missing discount:
  // PlanHotellingSampleSize in natgrad/verify/sample_size.h tells how many would.)
  natgrad::RandomEngine engine = natgrad::RandomStream(120, 0);
  natgrad::verify::RandomLqProblem lq = natgrad::verify::DrawRandomLqProblem(
      {.state_dim = 3, .action_dim = 1, .gamma = 0.9}, engine);
  const natgrad::verify::EpisodicLqProblem problem{std::move(lq.system), std::move(lq.policy), 10};
  const natgrad::verify::UnbiasedCheckOptions options{
      .batches = 200, .episodes_per_batch = 20, .false_failure_rate = 1e-4, .seed = 7};

  const auto good = natgrad::verify::CheckUnbiased(&MyReinforce, problem, options);
  std::cout << good.Describe() << "\n";

  // The same estimator with the discount forgotten must be rejected.
  const auto broken = natgrad::verify::CheckUnbiased(
      [](const auto& episodes, const auto& policy, double) {
        return MyReinforce(episodes, policy, 1.0);
      },
      problem, options);
  std::cout << broken.Describe() << "\n";
  return !good.rejected && broken.rejected ? 0 : 1;
}
