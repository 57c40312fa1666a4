#include "natgrad/report/paper_section.h"

#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <tuple>

#include <pugixml.hpp>

#include "natgrad/verify/sample_size.h"

namespace natgrad::report {
namespace {

std::string Number(const std::map<std::string, double>& h, const std::string& key,
                   const char* format, const std::string& absent) {
  const auto it = h.find(key);
  if (it == h.end()) return absent;
  char text[64];
  std::snprintf(text, sizeof text, format, it->second);
  return text;
}

// A share in [0, 1] as a percentage, "88 %".
std::string Share(const std::map<std::string, double>& h, const std::string& key) {
  const auto it = h.find(key);
  if (it == h.end()) return "?";
  return Number({{key, 100.0 * it->second}}, key, "%.0f %%", "?");
}

}  // namespace

SuiteResults ReadCtestJunit(const std::string& path) {
  // pugixml's parser is iterative: no nesting depth can exhaust the stack.
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_file(path.c_str());
  if (!parsed) {
    throw std::invalid_argument(
        path + ": cannot read a CTest JUnit file: " + parsed.description() +
        (parsed.status == pugi::status_file_not_found || parsed.status == pugi::status_io_error
             ? std::string()
             : " at byte " + std::to_string(parsed.offset)));
  }
  const pugi::xml_node suite = document.child("testsuite");
  if (!suite) throw std::invalid_argument(path + ": no <testsuite> element at the top");
  SuiteResults r;
  r.seconds = suite.attribute("time").as_double(0.0);
  for (const pugi::xml_node test : suite.children("testcase")) {
    ++r.tests;
    const bool ok =
        std::string_view(test.attribute("status").value()) == "run" && !test.child("failure");
    r.passed += ok ? 1 : 0;
    r.failed += ok ? 0 : 1;
  }
  return r;
}

ReportSection PaperSection(const std::map<std::string, std::map<std::string, double>>& headlines,
                           const std::optional<SuiteResults>& suite,
                           const std::optional<SuiteResults>& statistical) {
  const auto section = [&](const std::string& id) {
    const auto it = headlines.find(id);
    return it == headlines.end() ? std::map<std::string, double>{} : it->second;
  };
  const auto cart = section("cartpole"), arm = section("arm"), nac = section("nac_diagnostics");
  ReportSection s;
  s.id = "paper";
  s.title = "Paper vs measured";
  HtmlTable t{{"claim", "paper", "measured here"}, {}};
  t.rows.push_back({"optimal gain K* (cart-pole)",
                    "[5.71, 11.3, -82.1, -21.6] (stated at γ = 0.95)",
                    "[" + Number(cart, "K1", "%.2f", "?") + ", " + Number(cart, "K2", "%.2f", "?") +
                        ", " + Number(cart, "K3", "%.2f", "?") + ", " +
                        Number(cart, "K4", "%.2f", "?") + "] at γ = 0.99"});
  t.rows.push_back({"NAC converges (within 1 % of J*)", "under 10 simulated minutes",
                    "median " + Number(cart, "nac_median_minutes", "%.2f min", "not reached") +
                        ", " + Share(cart, "nac_fraction") +
                        " of the policies by 10 min (deterministic transitions); with the "
                        "paper's noise " +
                        Share(cart, "noisy_nac_fraction") + ", its critic still " +
                        Number(nac, "critic_paper_median_deg", "%.0f°", "?") +
                        " off the natural gradient after " +
                        Number(nac, "critic_transitions", "%.0f", "?") +
                        " transitions (median; 36 000 = 10 minutes)"});
  t.rows.push_back(
      {"true vanilla gradient converges", "over 2 hours",
       "median " + Number(cart, "vanilla_median_minutes", "%.2f min", "not reached in 10 min") +
           " at NAC's update times (α = 1)"});
  t.rows.push_back({"eNAC reaches a low cost", "within 100 trials",
                    Number(arm, "enac_trials_to_low_cost", "%.0f trials", "not reached") +
                        " (90 % of the improvement, median)"});
  t.rows.push_back({"eNAC converges", "300–400 trials",
                    Number(arm, "enac_trials_to_converged", "%.0f trials", "not reached") +
                        " (99 % of the improvement)"});
  t.rows.push_back({"episodic REINFORCE", "about 10× more trials",
                    Number(arm, "reinforce_trials_to_low_cost", "%.0f trials",
                           "low cost not reached in " +
                               Number(arm, "reinforce_trials", "%.0f", "?") + " trials")});
  s.tables.push_back(std::move(t));
  HtmlTable v{{"verification suite", "run", "passed", "failed", "seconds"}, {}};
  for (const auto& [label, key, results, flag] :
       {std::tuple{"tests other than statistical", "tests", &suite, "--tests"},
        {"statistical tests (stated false-failure rates)", "statistical_tests", &statistical,
         "--statistical-tests"}}) {
    if (!*results) {
      v.rows.push_back({label,
                        std::string("not run: pass ") + flag + " FILE (ctest --output-junit FILE)",
                        "-", "-", "-"});
      continue;
    }
    const SuiteResults& r = **results;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.1f", r.seconds);
    v.rows.push_back({label, std::to_string(r.tests), std::to_string(r.passed),
                      std::to_string(r.failed), seconds});
    s.headline[std::string(key) + "_run"] = r.tests;
    s.headline[std::string(key) + "_passed"] = r.passed;
  }
  char budget[32];
  std::snprintf(budget, sizeof budget, "%g", verify::kSuiteFalseFailureRate);
  v.rows.push_back({"false-failure budget of the statistical tests (docs/verification.md)", budget,
                    "-", "-", "-"});
  s.tables.push_back(std::move(v));
  s.text =
      "<p>The paper's column quotes its text; every measured cell is computed by this run "
      "(the sections above), and the verification rows are read from the test suite's own "
      "JUnit output.</p>";
  return s;
}

}  // namespace natgrad::report
