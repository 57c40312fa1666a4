// How to get a verdict on an estimator of your own: write it as a function from a batch of
// episodes to a gradient estimate, choose a problem (here an LQ system with a finite
// horizon), say what bias must be detected (δ) and with which error rates (α, β), and call
// VerifyUnbiased. Built against an installed
// natgrad and run by the test suite (installed_examples); exits 0 if the estimator passes and
// the deliberately broken one fails.
#include <iostream>
#include <vector>

#include "natgrad/verify/seed.h"
#include "natgrad/verify/verify_unbiased.h"

namespace {

// A user's estimator: REINFORCE, ∇J_N ≈ mean over episodes of (Σ_t ∇log π_t)·(R − b), with
// R = Σ_t γ^t c_t and b the mean return of the *other* episodes (so that b is independent of
// the episode it multiplies: the estimate stays unbiased).
// The batch holds the raw episodes (states, actions, costs), the policy and γ.
Eigen::VectorXd MyReinforce(const std::vector<natgrad::Episode>& episodes,
                            const natgrad::GaussianLinearPolicy& policy, double gamma) {
  const double M = static_cast<double>(episodes.size());
  std::vector<Eigen::VectorXd> scores;
  std::vector<double> returns;
  double total = 0.0;
  for (const natgrad::Episode& e : episodes) {
    Eigen::VectorXd score = Eigen::VectorXd::Zero(policy.ParameterCount());
    double R = 0.0, discount = 1.0;
    for (std::size_t t = 0; t < e.costs.size(); ++t, discount *= gamma) {
      score += policy.Score(e.states[t], e.actions[t]);
      R += discount * e.costs[t];
    }
    scores.push_back(score);
    returns.push_back(R);
    total += R;
  }
  Eigen::VectorXd g = Eigen::VectorXd::Zero(policy.ParameterCount());
  for (std::size_t i = 0; i < scores.size(); ++i) {
    g += scores[i] * (returns[i] - (total - returns[i]) / (M - 1.0));
  }
  return g / M;
}

}  // namespace

int main() {
  // A double integrator x' = Ax + Bu + w (0.1 s steps), episodes of N = 5, γ = 0.9.
  Eigen::Matrix2d A;
  A << 1, 0.1, 0, 1;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const natgrad::LinearQuadraticSystem system(A, Eigen::Vector2d(0, 0.1), I,
                                              Eigen::MatrixXd::Constant(1, 1, 0.1), 0.001 * I,
                                              0.01 * I, Eigen::Vector2d(1, 0), 0.9);
  const natgrad::GaussianLinearPolicy policy(Eigen::RowVector2d(-1, -0.5),
                                             Eigen::VectorXd::Constant(1, -2.0), 0.1);
  const natgrad::verify::Problem problem =
      natgrad::verify::Problem::FiniteHorizonLq(system, policy, 5);

  natgrad::verify::VerdictOptions options;
  options.relative_tolerance = 0.1;   // δ: detect a bias of 10 % of ‖∇J_N‖
  options.false_failure_rate = 1e-4;  // α: a correct estimator fails once in 10 000 runs
  options.false_pass_rate = 0.05;     // β: a bias beyond δ passes at most once in 20 runs
  options.seed = natgrad::verify::SeedFromEnvironment(7);  // NATGRAD_SEED=… replays another

  const natgrad::verify::VerdictReport good = natgrad::verify::VerifyUnbiased(
      [](const natgrad::verify::EpisodeBatch& batch) {
        return MyReinforce(batch.episodes, *batch.policy, batch.gamma);
      },
      problem, options);
  std::cout << good.Describe() << "\n\n";

  // The same estimator with the discount forgotten.
  const natgrad::verify::VerdictReport broken = natgrad::verify::VerifyUnbiased(
      [](const natgrad::verify::EpisodeBatch& batch) {
        return MyReinforce(batch.episodes, *batch.policy, 1.0);
      },
      problem, options);
  std::cout << broken.Describe() << "\n";
  return good.passed() && broken.verdict == natgrad::verify::Verdict::kFail ? 0 : 1;
}
