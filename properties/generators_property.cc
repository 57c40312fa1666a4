// The public generators (natgrad/verify/rapidcheck/): every case is valid as documented and
// prints files that read back to it; and what a failing property reports: a property that
// fails on every case ends on the simplest case the generators make, and a REINFORCE whose
// return drops its discount fails and shrinks to one state and one action, with the verdict and
// a system file that the reader (and so `natgrad reference lq --system`) takes.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include "natgrad/estimators/likelihood_ratio.h"
#include "natgrad/io/mdp_file.h"
#include "natgrad/io/system_file.h"
#include "natgrad/math/stein_equation.h"
#include "natgrad/verify/rapidcheck/decisive_property.h"
#include "natgrad/verify/rapidcheck/generators.h"
#include "natgrad/verify/rapidcheck/reaching_generators.h"
#include "natgrad/verify/rapidcheck/verdict_property.h"
#include "support/failure_of.h"

namespace natgrad::verify {
namespace {

using properties::Failure;
using properties::FailureOf;

// The file after the "case.json:" line of a printed case.
std::string CaseFile(const std::string& printed) {
  const std::string marker = "case.json:\n";
  const auto at = printed.find(marker);
  if (at == std::string::npos) return "";
  const std::string rest = printed.substr(at + marker.size());
  return rest.substr(0, rest.find("\n}") + 2);
}

double SmallestEigenvalue(const Eigen::MatrixXd& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()(0);
}

// Round-off of the eigenvalue solve and of A = A_K − BK at entries of order 1.
constexpr double kRoundOff = 1e-9;

// A truncating case's horizon truncates the infinite horizon within ε‖∇J‖; a finite one lies in
// [min_horizon, max_horizon].
template <class Case, class Options>
void RequireDocumentedHorizon(const Case& c, const Options& options, const Problem& problem) {
  if (c.kind == HorizonKind::kDiscounted) {
    RC_ASSERT(problem.targets().truncation_bias.norm() <=
              options.truncation * problem.targets().gradient.norm());
  } else {
    RC_ASSERT(c.horizon >= options.min_horizon && c.horizon <= options.max_horizon);
  }
}

RC_GTEST_PROP(Generators, LqCasesAreValidAsDocumented, ()) {
  const auto kind = *rc::gen::element(HorizonKind::kFinite, HorizonKind::kDiscounted);
  const LqCaseOptions options{.kind = kind, .max_state_dim = 4, .max_action_dim = 3};
  const LqCase c = *GenLqCase(options);
  const Eigen::Index n = c.system.state_dim(), m = c.system.action_dim();
  RC_ASSERT(n >= 1 && n <= 4 && m >= 1 && m <= 3);
  RC_ASSERT(SmallestEigenvalue(c.system.Q()) >= 0.1 - kRoundOff);
  RC_ASSERT(SmallestEigenvalue(c.system.R()) >= 0.1 - kRoundOff);
  RC_ASSERT(SmallestEigenvalue(c.system.Sigma0()) >= 0.01 - kRoundOff);
  RC_ASSERT(c.system.mu0()(0) >= 0.5);
  // √γ·ρ(A + BK) is one of the radii, or 0 for a nilpotent closed loop.
  const double radius =
      std::sqrt(c.system.gamma()) * SpectralRadius(c.system.A() + c.system.B() * c.policy.K());
  const auto& radii = options.discounted_radii;
  RC_ASSERT(radius < kRoundOff || std::any_of(radii.begin(), radii.end(), [&](double r) {
              return std::abs(radius - r) < 1e-6;
            }));
  RC_ASSERT(kind == HorizonKind::kFinite || c.system.gamma() < 1.0);
  RequireDocumentedHorizon(c, options, c.ToProblem());
  std::istringstream file(c.SystemFile());
  const SystemFile read = ParseSystemFile(file, "case.json");
  RC_ASSERT(read.system.A() == c.system.A());
  RC_ASSERT(read.system.SigmaT() == c.system.SigmaT());
  RC_ASSERT(read.sigma_min == c.policy.sigma_min());
}

RC_GTEST_PROP(Generators, MdpCasesAreValidAsDocumented, ()) {
  const auto kind = *rc::gen::element(HorizonKind::kFinite, HorizonKind::kDiscounted);
  const MdpCaseOptions options{
      .kind = kind, .max_states = 8, .max_branching = 2, .max_terminal = 2};
  const MdpCase c = *GenMdpCase(options);
  const Eigen::Index S = c.mdp.state_count(), A = c.mdp.action_count();
  RC_ASSERT(S >= 1 && S <= 8 && A >= 2 && A <= 3);
  const std::vector<Eigen::Index>& terminal = c.mdp.terminal_states();
  RC_ASSERT(static_cast<Eigen::Index>(terminal.size()) <= std::min<Eigen::Index>(2, S - 1));
  for (std::size_t k = 0; k < terminal.size(); ++k) {
    RC_ASSERT(terminal[k] == S - static_cast<Eigen::Index>(terminal.size() - k));
  }
  for (Eigen::Index a = 0; a < A; ++a) {
    for (Eigen::Index s = 0; s < S; ++s) RC_ASSERT(c.mdp.P(a).row(s).nonZeros() <= 2);
  }
  for (Eigen::Index s = 0; s < S; ++s) {
    RC_ASSERT(c.policy.Probabilities(s).minCoeff() >=
              std::exp(-options.max_logit_spread) / static_cast<double>(A) - kRoundOff);
  }
  const Problem problem = c.ToProblem();
  RC_ASSERT(problem.targets().gradient.norm() > 1e-9);
  RequireDocumentedHorizon(c, options, problem);
  std::istringstream file(c.ModelFile());
  const MdpFile read = ParseMdpFile(file, "case.json");
  for (Eigen::Index a = 0; a < A; ++a) {
    RC_ASSERT(Eigen::MatrixXd(read.mdp.P(a)) == Eigen::MatrixXd(c.mdp.P(a)));
  }
  RC_ASSERT(read.policy.features() == c.policy.features());
  RC_ASSERT(read.policy.theta() == c.policy.theta());
  RC_ASSERT(read.mdp.terminal_states() == terminal);
}

RC_GTEST_PROP(Generators, ReachingCasesAreValidAsDocumented, ()) {
  const ReachingCase c = *GenReachingCase();
  const Eigen::Index n = c.task.primitive().weight_count();
  RC_ASSERT(n >= 2 && n <= 5 && c.w.size() == n);
  RC_ASSERT(c.w.cwiseAbs().maxCoeff() <= 20.0);
  RC_ASSERT(c.task.goal() >= 1.0 && c.task.goal() <= 3.0);
  const Problem problem = c.ToProblem();
  RC_ASSERT(problem.targets().gradient.size() == n);
  RC_ASSERT(problem.targets().gradient.norm() > 0.0);
}

TEST(VerdictProperty, AFailingReachingPropertyEndsOnTheBareSpringDamper) {
  const Failure f = FailureOf([](const ReachingCase&) { RC_FAIL("always"); });
  EXPECT_NE(f.counterexample.find("reaching task: n = 2, N = 20 (tau = 0.5 s), 0 -> 1, sigma = 3 "
                                  "on the features' span, seed 0\nw = [0, 0]"),
            std::string::npos)
      << f.counterexample;
}

TEST(VerdictProperty, AFailingLqPropertyEndsOnTheSimplestLqCase) {
  const Failure f = FailureOf([](const LqCase&) { RC_FAIL("always"); });
  EXPECT_NE(f.counterexample.find("LQ, N = 1 (finite horizon): n = 1, m = 1, seed 0"),
            std::string::npos)
      << f.counterexample;
  EXPECT_NE(f.counterexample.find("--theta 0,0 --horizon 1"), std::string::npos);
  std::istringstream file(CaseFile(f.counterexample));
  const SystemFile simplest = ParseSystemFile(file, "case.json");
  EXPECT_EQ(simplest.system.A()(0, 0), 0.0);  // x' = u + w
  EXPECT_EQ(simplest.system.B()(0, 0), 1.0);
  EXPECT_EQ(simplest.system.Q()(0, 0), 1.0);
  EXPECT_EQ(simplest.system.gamma(), 1.0);
}

TEST(VerdictProperty, AFailingMdpPropertyEndsOnTheSimplestMdpCase) {
  const Failure f = FailureOf([](const MdpCase&) { RC_FAIL("always"); });
  EXPECT_NE(f.counterexample.find("finite MDP, N = 1 (finite horizon): S = 1, A = 2, k = 1"),
            std::string::npos)
      << f.counterexample;
  std::istringstream file(CaseFile(f.counterexample));
  const MdpFile simplest = ParseMdpFile(file, "case.json");
  EXPECT_EQ(simplest.policy.theta()(0), 0.0);  // the uniform policy
  EXPECT_EQ(simplest.mdp.costs()(0, 1), 1.0);  // c(s, a) = a
}

TEST(VerdictProperty, TheOneStepEpisodeIsDrawnOnlyWhenAskedFor) {
  // N = 0 hides a dropped discount, a reward-to-go from t + 1 and a dropped last step: the
  // default draws N ≥ 1, and a property failing everywhere shrinks to N = 0 only when
  // min_horizon = 0 allows it.
  const auto always = [](const LqCase&) { RC_FAIL("always"); };
  EXPECT_EQ(FailureOf(always).counterexample.find("N = 0"), std::string::npos);
  const rc::Gen<LqCase> with_one_step = GenLqCase({.min_horizon = 0});
  const Failure f = FailureOf([&] {
    const LqCase c = *with_one_step;
    RC_FAIL("always, N = " + std::to_string(c.horizon));
  });
  EXPECT_NE(f.description.find("always, N = 0"), std::string::npos) << f.description;
  const auto refusal = [](const auto& make) {
    try {
      (void)make();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no refusal");
  };
  EXPECT_EQ(refusal([] { return GenMdpCase({.max_horizon = 0}); }),
            "max_horizon: must be >= min_horizon (1), got 0 (min_horizon = 0 allows the "
            "one-step episode, N = 0)");
  EXPECT_EQ(refusal([] { return GenLqCase({.min_horizon = -1}); }),
            "min_horizon: must be >= 0, got -1");
}

TEST(VerdictProperty, AReinforceWithoutItsDiscountShrinksToOneStateAndOneAction) {
  // Planted: the return summed without γ^t. Invisible at γ = 1 and at N = 0; at γ = 0.9 and a
  // few steps small enough that a shrink step's verdict may be inconclusive and the shrinking
  // stop at n = 2 (1 of 8 RapidCheck seeds did, this suite's among them), so γ ∈ {1, 0.5}:
  // towards 1, where it cannot go (8 of 8 seeds reach n = 1, with or without the controls).
  const BatchEstimator undiscounted = [](const EpisodeBatch& b) {
    return EstimateReinforce(b.episodes, *b.policy, 1.0, Baseline::kNone).gradient;
  };
  const PropertyCheckOptions fast{.batch_sizes = {20}};
  const rc::Gen<LqCase> cases = GenLqCase({.gammas = {1.0, 0.5}});
  const Failure f = FailureOf([&] { RequireUnbiased(undiscounted, *cases, fast); });
  EXPECT_NE(f.description.find("verdict: fail"), std::string::npos) << f.description;
  EXPECT_NE(f.counterexample.find("n = 1, m = 1"), std::string::npos) << f.counterexample;
  std::istringstream file(CaseFile(f.counterexample));
  const SystemFile shrunk = ParseSystemFile(file, "case.json");
  EXPECT_LT(shrunk.system.gamma(), 1.0);
}

TEST(VerdictProperty, ADecisivePropertyNeedsMostOfItsCasesDecided) {
  // natgrad's GPOMDP on finite MDPs at RequireUnbiased's defaults decides most cases; the same
  // estimator at 1 000 episodes a case decides few, and the decisive recipe rejects that
  // property where the plain one passes it. 20 cases each (the rates: the property's own).
  const BatchEstimator gpomdp = [](const EpisodeBatch& b) {
    return EstimateGpomdp(b.scored, Baseline::kOptimal).gradient;
  };
  const VerdictCounts decided = CheckDecisiveProperty(
      [&](const MdpCase& c) { RequireUnbiased(gpomdp, c); }, kDefaultDecisiveShare, 20);
  EXPECT_EQ(decided.total(), 20) << decided.Describe();
  EXPECT_EQ(decided.fail, 0) << decided.Describe();
  const PropertyCheckOptions starved{.max_episodes_per_case = 1'000};
  const auto weak = [&](const LqCase& c) { RequireUnbiased(gpomdp, c, starved); };
  VerdictCounts undecided;
  EXPECT_NONFATAL_FAILURE(undecided = CheckDecisiveProperty(weak, kDefaultDecisiveShare, 20),
                          "the property had no power at its tolerance");
  EXPECT_LT(undecided.DecisiveShare(), kDefaultDecisiveShare) << undecided.Describe();
  EXPECT_EQ(undecided.fail, 0) << undecided.Describe();
  // A failing property is reported as such, its counterexample shown.
  EXPECT_NONFATAL_FAILURE(
      (void)CheckDecisiveProperty([](const LqCase&) { RC_FAIL("always"); }, 0.0, 20),
      "the property failed after 0 cases");
}

TEST(VerdictProperty, TheCaseRateIsTheFamilyRateOverTheCases) {
  const int cases = rc::detail::configuration().testParams.maxSuccess;
  EXPECT_DOUBLE_EQ(CaseFalseFailureRate(1e-3), 1e-3 / cases);
  EXPECT_THROW((void)CaseFalseFailureRate(0.0), std::invalid_argument);
  EXPECT_THROW((void)GenLqCase({.kind = HorizonKind::kDiscounted, .gammas = {1.0}}),
               std::invalid_argument);
  EXPECT_THROW((void)GenMdpCase({.max_actions = 1}), std::invalid_argument);
}

}  // namespace
}  // namespace natgrad::verify
