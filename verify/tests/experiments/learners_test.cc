// The learners and the cart-pole experiment: small, fast versions of the paper's runs.
#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <omp.h>

#include "app/experiments/cart_pole_experiment.h"
#include "natgrad/learners/true_gradient_learner.h"
#include "natgrad/math/stein_equation.h"
#include "natgrad/model/cart_pole.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/riccati_equation.h"
#include "support/refusal.h"

namespace natgrad::app {
namespace learners_test {

TEST(CartPoleExperiment, InitialPoliciesFollowThePapersDrawAndAreStable) {
  const LinearQuadraticSystem system = CartPole(0.95);
  const std::vector<GaussianLinearPolicy> policies = DrawPaperInitialPolicies(system, 50, 3);
  ASSERT_EQ(policies.size(), 50u);
  const Eigen::RowVector4d centre(10, 15, -90, -25);
  for (const GaussianLinearPolicy& p : policies) {
    EXPECT_LE((p.K() - centre).cwiseAbs().maxCoeff(), 400.0);
    EXPECT_GE(p.Sigma()(0), 0.1);
    EXPECT_LE(p.Sigma()(0), 0.9);
    EXPECT_LT(std::sqrt(0.95) * SpectralRadius(system.A() + system.B() * p.K()), 1.0);
  }
  // Reproducible from the seed alone.
  EXPECT_EQ(DrawPaperInitialPolicies(system, 50, 3)[17].Theta(), policies[17].Theta());
}

TEST(CartPoleExperiment, DrawsAsManyInitialPoliciesAsTheCommandLineAllows) {
  // Provenance: a fixed cap of 10⁶ draws refused every count above ≈ 32 600 at γ = 0.95
  // (3.3 % of the draws are stable); the cap now grows with the count.
  EXPECT_EQ(DrawPaperInitialPolicies(CartPole(0.95), 33'000, 1).size(), 33'000u);
}

TEST(TrueGradientLearner, NaturalGradientReachesTheRiccatiOptimum) {
  // Provenance: the centre policy at γ = 0.99, NAC's step rule, 2 000 updates.
  const LinearQuadraticSystem system = CartPole(0.99);
  const reference::RiccatiSolution optimum = reference::SolveDiscountedRiccati(system);
  const std::vector<long long> schedule = [] {
    std::vector<long long> s;
    for (long long k = 1; k <= 2000; ++k) s.push_back(30 * k);
    return s;
  }();
  const LearnerSummary run = RunTrueGradient(system, CartPoleCentrePolicy(), TrueGradient::kNatural,
                                             NacOptions().step, schedule, kCartPoleTimeStep);
  EXPECT_TRUE(run.completed()) << run.message;
  const Trace& trace = run.trace;
  // It converges (no limit cycle): over the last 1 000 updates J stays within 1e-6 of J*,
  // and K within 0.1 % of K*.
  const double J_opt =
      reference::DiscountedCost(system, optimum.K, Eigen::VectorXd::Constant(1, kPaperSigmaMin));
  for (std::size_t k = trace.size() - 1000; k < trace.size(); ++k) {
    ASSERT_LT(trace[k].J.value(), (1.0 + 1e-6) * J_opt) << "update " << k;
  }
  const Eigen::VectorXd K = trace.back().theta.head(4);
  EXPECT_LT((K.transpose() - optimum.K).norm(), 1e-3 * optimum.K.norm());
}

TEST(NacLearner, ReachesTheOptimumWhenTheCriticIsExact) {
  // With deterministic transitions LSTD-Q is exact (lstdq_critic_test), so NAC must behave as
  // the true natural gradient, which takes every initial policy within 1 % of J* in 10
  // simulated minutes. Provenance: the 12 of the paper's 100 initial policies (seed 1, γ =
  // 0.99) that missed 1 % while the critic refused A below an LU reciprocal condition of 1e-12:
  // high gains put the states so close to a subspace that κ(A) ≈ 1e14, and these runs went
  // without a critic for more than 80 % of their transitions. With that test relaxed to d·ε,
  // Sherman–Morrison updates of such an A turned 25 of the 100 runs unstable.
  const LinearQuadraticSystem system = CartPoleWithNoiseScale(0.99, 0.0);
  const std::vector<GaussianLinearPolicy> initial = DrawPaperInitialPolicies(system, 100, 1);
  const double J_opt =
      reference::DiscountedCost(system, reference::SolveDiscountedRiccati(system).K,
                                Eigen::VectorXd::Constant(1, kPaperSigmaMin));
  NacOptions options;
  for (const int i : {1, 39, 40, 45, 46, 50, 60, 62, 65, 84, 87, 88}) {
    const LearnerSummary run = RunNac(system, initial[i], CartPoleAcceptableRegion{}, options,
                                      RandomSeed{1, static_cast<std::uint64_t>(i)});
    EXPECT_TRUE(MinutesToReach(run.trace, 1.01 * J_opt).has_value())
        << "initial policy " << i << ": " << run.message;
  }
}

TEST(CartPoleExperiment, SameSeedGivesTheSameTracesWhateverTheThreadCount) {
  CartPoleExperimentOptions options;
  options.policies = 4;
  options.minutes = 1.0;
  const CartPoleExperiment parallel = RunCartPoleExperiment(options);
  omp_set_num_threads(1);
  const CartPoleExperiment serial = RunCartPoleExperiment(options);
  for (int i = 0; i < 4; ++i) {
    ASSERT_EQ(parallel.runs[i].trace.size(), serial.runs[i].trace.size());
    EXPECT_EQ(parallel.runs[i].trace.back().theta, serial.runs[i].trace.back().theta);
    EXPECT_EQ(parallel.runs[i].trace.back().J, serial.runs[i].trace.back().J);
    EXPECT_EQ(parallel.runs[i].message, serial.runs[i].message);
  }
}

TEST(CartPoleExperiment, SummaryCountsPoliciesThatNeverArriveAsInfinitelySlow) {
  // Four traces reaching J ≤ 1.01·J* (J* = 100) at minutes 1, 2 and 3, and one never.
  const auto trace = [](double minute) {
    LearnerSummary run;
    run.trace.push_back({0, 0, 0.0, Eigen::VectorXd::Zero(5), 200.0});
    if (minute > 0) run.trace.push_back({1, 1, 60.0 * minute, Eigen::VectorXd::Zero(5), 100.5});
    return run;
  };
  const ConvergenceSummary s = Summarise({trace(1), trace(2), trace(3), trace(-1)}, 100.0);
  EXPECT_DOUBLE_EQ(s.fraction_within_1pct_10min, 0.75);
  EXPECT_DOUBLE_EQ(*s.q25_minutes_to_1pct, 1.75);  // type-7 quantiles of {1, 2, 3, ∞}
  EXPECT_DOUBLE_EQ(*s.median_minutes_to_1pct, 2.5);
  EXPECT_FALSE(s.q75_minutes_to_1pct.has_value());  // between 3 and ∞
  EXPECT_THROW(Summarise({}, 100.0), std::invalid_argument);
}

TEST(CartPoleExperiment, MethodNamesRoundTripAndBadNamesAreNone) {
  for (const char* name : {"nac", "vanilla", "natural", "enac", "reinforce", "gpomdp"}) {
    EXPECT_EQ(CartPoleMethodName(FindCartPoleMethod(name).value()), name);
  }
  EXPECT_FALSE(FindCartPoleMethod("sarsa").has_value());
  EXPECT_EQ(CartPoleMethodNames(), "nac, vanilla, natural, enac, reinforce, gpomdp");
}

TEST(CartPoleExperiment, OptionsNameTheFieldTheyBreakAndKeepNestedOptionsTheirOwn) {
  const auto refusal = [](auto edit) {
    CartPoleExperimentOptions o;
    edit(o);
    return testing::RefusalOf([&] { o.Validate(); });
  };
  EXPECT_EQ(refusal([](auto&) {}), "");
  EXPECT_EQ(refusal([](auto& o) { o.noise_scale = -1.0; }),
            "noise_scale: must lie in [0, 1e+06], got -1");
  EXPECT_EQ(refusal([](auto& o) { o.minutes = 0.0; }), "minutes: must be finite and > 0, got 0");
  EXPECT_EQ(refusal([](auto& o) { o.nac.max_transitions = 10; }),
            "nac.max_transitions: set by the experiment from minutes; leave its default");
  EXPECT_EQ(refusal([](auto& o) { o.episodic.step.size = 2.0; }),
            "episodic.step: set by the experiment from nac.step (eNAC) or likelihood_ratio_step "
            "(REINFORCE, GPOMDP); leave its default");
}

}  // namespace learners_test
}  // namespace natgrad::app
