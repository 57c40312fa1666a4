// Property-testing an estimator of one's own: a GPOMDP written from the raw costs and the score
// columns of a batch, checked on generated LQ systems and finite MDPs. Each case gets a
// verdict of natgrad's harness at the property's false-failure rate split over the cases; on
// a failure RapidCheck shrinks the problem to the smallest one that still fails and prints it
// with its system or MDP file and the natgrad call that computes its references. Built
// against an installed natgrad and run by the test suite (installed_examples; planted_bugs
// plants two bugs in a copy and checks what the failures report).
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/rapidcheck/verdict_property.h"

namespace {

using natgrad::verify::EpisodeBatch;

// GPOMDP (eq. 12 without a baseline): the mean over episodes of
// Σ_t (Σ_{k≤t} ∇log π_k)·γ^t c_t, from each episode's undiscounted costs c_t.
Eigen::VectorXd MyGpomdp(const EpisodeBatch& batch) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(batch.scored.front().scores.rows());
  for (std::size_t e = 0; e < batch.scored.size(); ++e) {
    const Eigen::MatrixXd& scores = batch.scored[e].scores;
    const std::vector<double>& costs = batch.episodes[e].costs;
    Eigen::VectorXd score_so_far = Eigen::VectorXd::Zero(g.size());
    double discount = 1.0;
    for (Eigen::Index t = 0; t < scores.cols(); ++t) {
      score_so_far += scores.col(t);
      g += score_so_far * (discount * costs[static_cast<std::size_t>(t)]);
      discount *= batch.gamma;
    }
  }
  return g / static_cast<double>(batch.scored.size());
}

// α = 1e-3 for each property, split over its cases; δ = 25 %, β = 5 % per case.
RC_GTEST_PROP(MyGpomdp, IsUnbiasedOnLqSystems, (const natgrad::verify::LqCase& c)) {
  natgrad::verify::RequireUnbiased(MyGpomdp, c);
}

RC_GTEST_PROP(MyGpomdp, IsUnbiasedOnFiniteMdps, (const natgrad::verify::MdpCase& c)) {
  natgrad::verify::RequireUnbiased(MyGpomdp, c);
}

}  // namespace
