#include "app/report/paper_section.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "app/experiments/cart_pole_experiment.h"
#include "app/experiments/footnote_two.h"
#include "natgrad/learners/nac_learner.h"
#include "natgrad/verify/sample_size.h"

namespace natgrad::app::report {
namespace {

std::string Number(const std::map<std::string, double>& h, const std::string& key,
                   const char* format, const std::string& absent) {
  const auto it = h.find(key);
  if (it == h.end()) return absent;
  char text[64];
  std::snprintf(text, sizeof text, format, it->second);
  return text;
}

// The headline share `key` as a percentage, "?" if absent.
std::string Share(const std::map<std::string, double>& h, const std::string& key) {
  const auto it = h.find(key);
  return it == h.end() ? "?" : Percent(it->second);
}

// The vanilla gradient's median minutes to 1 % over NAC's, "1.01 ×", or "?" if either is absent.
std::string VanillaToNac(const std::map<std::string, double>& cart) {
  const auto vanilla = cart.find("vanilla_median_minutes"), nac = cart.find("nac_median_minutes");
  if (vanilla == cart.end() || nac == cart.end()) return "? ×";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f ×", vanilla->second / nac->second);
  return text;
}

}  // namespace

ReportSection PaperSection(const std::map<std::string, std::map<std::string, double>>& headlines,
                           const std::optional<SuiteResults>& suite,
                           const std::optional<SuiteResults>& statistical) {
  const auto section = [&](const std::string& id) {
    const auto it = headlines.find(id);
    return it == headlines.end() ? std::map<std::string, double>{} : it->second;
  };
  const auto cart = section("cartpole"), arm = section("arm"), nac = section("nac_diagnostics"),
             information = section("nac_information"), footnote = section("footnote2");
  ReportSection s;
  s.id = "paper";
  s.title = "Paper vs measured";
  HtmlTable t{
      {"claim", "paper", "measured here", "verdict", "settings († where the paper is silent)"}, {}};
  const auto value = [](const std::map<std::string, double>& h,
                        const std::string& key) -> std::optional<double> {
    const auto it = h.find(key);
    return it == h.end() ? std::nullopt : std::optional<double>(it->second);
  };

  // K*: agreement within 1 % per gain (the paper's first gain, 5.71, is 0.5 % below the
  // Riccati gain at γ = 0.99; at the stated 0.95 the gains differ by far more).
  const std::array<double, 4> paper_gain = {5.71, 11.3, -82.1, -21.6};
  bool gain_matches = true;
  for (int i = 0; i < 4; ++i) {
    std::string key = "K";  // appended, not "K" + …: GCC 12 warns falsely (-Wrestrict)
    key += std::to_string(i + 1);
    const auto k = value(cart, key);
    gain_matches =
        gain_matches && k && std::abs(*k - paper_gain[i]) <= 0.01 * std::abs(paper_gain[i]);
  }
  t.rows.push_back({"optimal gain K* (cart-pole)",
                    "[5.71, 11.3, -82.1, -21.6] (stated at γ = 0.95)",
                    "[" + Number(cart, "K1", "%.2f", "?") + ", " + Number(cart, "K2", "%.2f", "?") +
                        ", " + Number(cart, "K3", "%.2f", "?") + ", " +
                        Number(cart, "K4", "%.2f", "?") + "] at γ = 0.99",
                    gain_matches ? "reproduced with a stated deviation: within 1 % per gain, the "
                                   "Riccati gain at γ = 0.99, not at the stated 0.95"
                                 : "not reproduced: a gain differs by more than 1 %",
                    "γ = 0.99; σ = σ_min = 0.1 †"});

  // NAC under 10 minutes: reproduced noise-free if most policies arrive by then.
  const auto nac_share = value(cart, "nac_fraction"),
             noisy_share = value(cart, "noisy_nac_fraction");
  const bool nac_arrives = nac_share && *nac_share >= 0.5;
  const bool noisy_arrives = noisy_share && *noisy_share >= 0.5;
  const NacOptions defaults;
  char nac_settings[256];
  std::snprintf(nac_settings, sizeof nac_settings,
                "γ = 0.99, λ = %g, β = %g, ε = 1°, h = %d †, step α = %g † with a Fisher trust "
                "region of %g †; transition noise: none (the paper's Σ_T = 0.01Σ₀ in the last "
                "clause)",
                defaults.lambda, defaults.beta, defaults.window, defaults.step.size,
                defaults.step.max_fisher_length);
  t.rows.push_back(
      {"NAC converges (within 1 % of J*)", "under 10 simulated minutes",
       "median " + Number(cart, "nac_median_minutes", "%.2f min", "not reached") + ", " +
           Share(cart, "nac_fraction") +
           " of the policies by 10 min (deterministic transitions); with the paper's noise " +
           Share(cart, "noisy_nac_fraction") + ", its critic still " +
           Number(nac, "critic_paper_median_deg", "%.0f°", "?") +
           " off the natural gradient after " + Number(nac, "critic_transitions", "%.0f", "?") +
           " transitions (median; 36 000 = 10 minutes)",
       !nac_arrives ? "not reproduced: most policies miss 1 % by 10 minutes"
       : noisy_arrives
           ? "reproduced"
           : std::string("reproduced with a stated deviation: only without transition noise; "
                         "with the paper's Σ_T ") +
                 (value(information, "information_limited").value_or(0.0) == 1.0
                      ? "the information is not there"
                      : "the optimum test does not show an information limit") +
                 ": an ideal policy-iteration step from the optimum with a critic of " +
                 Number(information, "optimum_transitions", "%.0f", "?") +
                 " transitions stays within 1 % in " +
                 Number(information, "optimum_paper_within", "%.0f", "?") + " of " +
                 Number(information, "optimum_paper_runs", "%.0f", "?") + " runs (predicted " +
                 Share(information, "optimum_paper_resampled_share") + ")",
       nac_settings});

  const auto vanilla = value(cart, "vanilla_median_minutes");
  const std::string alpha = Number(cart, "vanilla_step", "%g", "?");
  t.rows.push_back(
      {"true vanilla gradient converges", "over 2 hours (over 12 × NAC's time)",
       "median " + Number(cart, "vanilla_median_minutes", "%.2f min", "not reached in 10 min") +
           " at NAC's update times (α = " + alpha + "), " + VanillaToNac(cart) + " NAC's",
       vanilla && *vanilla <= 10.0
           ? "not reproduced: within 1 % in under 10 minutes for most policies"
           : "consistent: not within 1 % by 10 minutes (2 hours are not simulated)",
       "γ = 0.99, fixed step α = " + alpha + " †, the best of " +
           CartPoleExperimentOptions::kPairedVanillaGrid +
           " by median minutes to 1 % at NAC's update times"});

  const auto enac_low = value(arm, "enac_trials_to_low_cost");
  t.rows.push_back({"eNAC reaches a low cost", "within 100 trials",
                    Number(arm, "enac_trials_to_low_cost", "%.0f trials", "not reached") +
                        " (90 % of the improvement, median)",
                    enac_low && *enac_low <= 100.0 ? "reproduced" : "not reproduced",
                    "κ = 120 †, 15 episodes per update †, σ = 3 × the reach †; \"low cost\": "
                    "90 % of the improvement †"});
  const auto enac_converged = value(arm, "enac_trials_to_converged");
  t.rows.push_back(
      {"eNAC converges", "300–400 trials",
       Number(arm, "enac_trials_to_converged", "%.0f trials", "not reached") +
           " (99 % of the improvement)",
       !enac_converged ? "not reproduced: not converged"
       : *enac_converged <= 400
           ? (*enac_converged < 300 ? "reproduced, sooner than the paper" : "reproduced")
           : "not reproduced: later than 400 trials",
       "as above; \"converged\": 99 % of the improvement †"});
  const auto reinforce_low = value(arm, "reinforce_trials_to_low_cost");
  const auto reinforce_trials = value(arm, "reinforce_trials");
  const double enac_trials = enac_low.value_or(0.0);
  const double ratio =
      reinforce_low ? *reinforce_low / enac_trials : reinforce_trials.value_or(0.0) / enac_trials;
  char ratio_text[96];
  std::snprintf(ratio_text, sizeof ratio_text, "%s%.0f× eNAC's trials",
                reinforce_low ? "" : "more than ", ratio);
  t.rows.push_back(
      {"episodic REINFORCE", "about 10× more trials",
       Number(
           arm, "reinforce_trials_to_low_cost", "%.0f trials",
           "low cost not reached in " + Number(arm, "reinforce_trials", "%.0f", "?") + " trials") +
           " (" + ratio_text + ")",
       enac_low && ratio >= 5.0 ? "reproduced" : "not reproduced",
       "α = 30 † (the best stable step of a grid), the leave-one-out optimal baseline"});

  // Footnote 2: agreement within a factor of 2 of the quoted sample counts.
  const auto baxter = value(footnote, GpomdpName(0.95) + "_samples_to_45deg");
  t.rows.push_back(
      {"GPOMDP on Baxter et al.'s MDP, eligibility discount 0.95", "about 1000 samples to 45°",
       Number(footnote, GpomdpName(0.95) + "_samples_to_45deg", "%.0f samples",
              "not within the sizes measured"),
       baxter && *baxter >= 500 && *baxter <= 2000
           ? "reproduced"
           : "not reproduced: the median angle needs another number of samples (the paper's "
             "policy and its \"within 45°\" statistic are not stated)",
       "θ = 0 †, the median over repetitions †, the reward of the state arrived at"});
  const auto gullapalli = value(footnote, GpomdpName(0.0) + "_samples_to_45deg");
  t.rows.push_back({"Gullapalli's estimator (immediate credit, GPOMDP at β = 0)",
                    "fewer than 20 samples",
                    Number(footnote, GpomdpName(0.0) + "_samples_to_45deg", "%.0f samples",
                           "not within the sizes measured") +
                        ", but never closer than " +
                        Number(footnote, GpomdpName(0.0) + "_exact_deg", "%.0f°", "?"),
                    gullapalli && *gullapalli < 20 ? "reproduced" : "not reproduced",
                    "the estimator read as GPOMDP with β = 0 †; θ = 0 †"});
  s.tables.push_back(std::move(t));
  HtmlTable v{{"verification suite", "run", "passed", "failed", "not run", "seconds"}, {}};
  for (const auto& [label, key, results, flag] :
       {std::tuple{"tests other than statistical", "tests", &suite, "--tests"},
        {"statistical tests (stated false-failure rates)", "statistical_tests", &statistical,
         "--statistical-tests"}}) {
    if (!*results) {
      v.rows.push_back({label,
                        std::string("not run: pass ") + flag + " FILE (ctest --output-junit FILE)",
                        "-", "-", "-", "-"});
      continue;
    }
    const SuiteResults& r = **results;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", r.seconds);
    const int run = r.passed + r.failed;
    v.rows.push_back({label, std::to_string(run), std::to_string(r.passed),
                      std::to_string(r.failed), std::to_string(r.not_run), seconds});
    s.headline[std::string(key) + "_run"] = run;
    s.headline[std::string(key) + "_passed"] = r.passed;
  }
  char budget[32];
  std::snprintf(budget, sizeof budget, "%g", verify::kSuiteFalseFailureRate);
  v.rows.push_back({"false-failure budget of the statistical tests (docs/verification.md)", budget,
                    "-", "-", "-", "-"});
  s.tables.push_back(std::move(v));
  s.text =
      "<p>The paper's column quotes its text; every measured cell is computed by this run "
      "(the sections above), and the verification rows are read from the test suite's own "
      "JUnit output. The verdicts follow fixed rules: K* agrees within 1 % per gain; NAC "
      "converges when at least half the policies are within 1 % of J* by 10 minutes (with "
      "and without the paper's transition noise); the vanilla gradient's \"over 2 hours\" "
      "holds while its median does not reach 1 % within the 10 minutes simulated; eNAC "
      "needs at most 100 trials to a low cost and 400 to converge; REINFORCE at least 5× "
      "eNAC's trials; footnote 2's sample counts agree within a factor of 2 (1000) or below "
      "the bound (20).</p>";
  return s;
}

}  // namespace natgrad::app::report
