#include "natgrad/io/mdp_file.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/document_errors.h"

namespace natgrad {
namespace mdp_file_test {

// Provenance: docs/examples/two_state_mdp.json.
constexpr char kValid[] = R"({"states": 2, "actions": 2, "gamma": 0.9,
  "transitions": [[0, 0, 0, 0.9], [0, 0, 1, 0.1], [0, 1, 1, 0.8], [0, 1, 0, 0.2],
                  [1, 0, 1, 1.0], [1, 1, 0, 1.0]],
  "costs": [[1, 2], [0, 3]], "start": [1, 0],
  "features": [[0, 0], [1, 0], [0, 0], [0, 1]], "theta": [0.5, -0.5]})";

std::string ErrorOf(const std::string& text) {
  return testing::ErrorOf(&ParseMdpFile, text, "mdp.json");
}

using testing::ExpectRefusals;

TEST(MdpFile, ParsesTheDocumentedExample) {
  std::istringstream in(kValid);
  const MdpFile file = ParseMdpFile(in, "mdp.json");
  EXPECT_EQ(file.mdp.state_count(), 2);
  EXPECT_EQ(file.mdp.action_count(), 2);
  EXPECT_EQ(file.mdp.gamma(), 0.9);
  EXPECT_EQ(file.policy.theta(), Eigen::Vector2d(0.5, -0.5));
}

TEST(MdpFile, WhatIsWrittenReadsBackBitForBit) {
  // Probabilities and features with no short decimal form (1/3, 1/7, √2), and θ ≠ 0.
  std::vector<FiniteMdp::Transitions> P(2, FiniteMdp::Transitions(3, 3));
  const std::vector<Eigen::Triplet<double>> first = {
      {0, 0, 1.0 / 3}, {0, 2, 2.0 / 3}, {1, 1, 1.0}, {2, 0, 1.0 / 7}, {2, 1, 6.0 / 7}};
  const std::vector<Eigen::Triplet<double>> second = {{0, 1, 1.0}, {1, 2, 1.0}, {2, 2, 1.0}};
  P[0].setFromTriplets(first.begin(), first.end());
  P[1].setFromTriplets(second.begin(), second.end());
  const FiniteMdp mdp(P, Eigen::MatrixXd::Constant(3, 2, std::sqrt(2.0)),
                      Eigen::Vector3d(0.1, 0.2, 0.7), 0.95);
  const GibbsPolicy policy(3, 2, Eigen::MatrixXd::Constant(6, 2, 1.0 / 3).cwiseSqrt(),
                           Eigen::Vector2d(0.3, -1.0 / 7));
  std::ostringstream out;
  WriteMdpFile(out, mdp, policy);
  std::istringstream in(out.str());
  const MdpFile file = ParseMdpFile(in, "written.json");
  for (Eigen::Index a = 0; a < 2; ++a) {
    EXPECT_EQ(Eigen::MatrixXd(file.mdp.P(a)), Eigen::MatrixXd(mdp.P(a))) << "action " << a;
  }
  EXPECT_EQ(file.mdp.costs(), mdp.costs());
  EXPECT_EQ(file.mdp.start(), mdp.start());
  EXPECT_EQ(file.mdp.gamma(), mdp.gamma());
  EXPECT_EQ(file.policy.features(), policy.features());
  EXPECT_EQ(file.policy.theta(), policy.theta());
  const GibbsPolicy other(2, 2, Eigen::MatrixXd::Ones(4, 1), Eigen::VectorXd::Zero(1));
  EXPECT_THROW(WriteMdpFile(out, mdp, other), std::invalid_argument);
}

TEST(MdpFile, TerminalStatesAreReadAndWrittenAndMustBeAbsorbingAtZeroCost) {
  // State 1 under both actions of the example made a self-loop at zero cost: terminal.
  std::string valid = kValid;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"[1, 1, 0, 1.0]", "[1, 1, 1, 1.0]"},
        {"[0, 3]", "[0, 0]"},
        {"\"theta\": [0.5, -0.5]", "\"theta\": [0.5, -0.5], \"terminal\": [1]"}}) {
    valid.replace(valid.find(from), from.size(), to);
  }
  std::istringstream in(valid);
  const MdpFile file = ParseMdpFile(in, "mdp.json");
  EXPECT_EQ(file.mdp.terminal_states(), std::vector<Eigen::Index>{1});
  std::ostringstream out;
  WriteMdpFile(out, file.mdp, file.policy);
  std::istringstream written(out.str());
  EXPECT_EQ(ParseMdpFile(written, "written.json").mdp.terminal_states(),
            std::vector<Eigen::Index>{1});
  ExpectRefusals(&ParseMdpFile, valid, "mdp.json",
                 {{"\"terminal\": [1]", "\"terminal\": [2]",
                   "mdp.json: terminal[0]: must be a whole number in [0, 2), got 2"},
                  {"\"terminal\": [1]", "\"terminal\": [0]",
                   "mdp.json: terminal state 0 must be absorbing: transitions[0] row 0 needs "
                   "P(s|s, a) = 1, got 0.9"}});
}

TEST(MdpFile, CountsMustBeBackedByTheDataBeforeAnythingIsAllocated) {
  // Provenance: a 130-byte file declaring 99 999 999 actions made the earlier reader allocate
  // 2.35 GB before it failed.
  ExpectRefusals(
      &ParseMdpFile, kValid, "mdp.json",
      {{"\"actions\": 2", "\"actions\": 99999999",
        "mdp.json: features: must have 199999998 rows (S·A, one per state-action pair), got 4"},
       {"\"states\": 2", "\"states\": 100000000",
        "mdp.json: costs: must have 100000000 rows (one per state), got 2"},
       {"\"states\": 2", "\"states\": 100000001",
        "mdp.json: states: must be a whole number in [0, 100000001), got 100000001"},
       {"\"states\": 2", "\"states\": 0", "mdp.json: states: must be >= 1, got 0"},
       {"\"states\": 2", "\"states\": 2.5",
        "mdp.json: states: must be a whole number in [0, 100000001), got 2.5"}});
}

TEST(MdpFile, ErrorsNameTheEntryAndTheRule) {
  ExpectRefusals(
      &ParseMdpFile, kValid, "mdp.json",
      {{"[1, 0, 1, 1.0]", "[1, 0, 2, 1.0]",
        "mdp.json: transitions[4][2]: must be a whole number in [0, 2), got 2"},
       {"[1, 0, 1, 1.0]", "[1, 0, 1]",
        "mdp.json: transitions[4]: must be [s, a, s', p], got 3 entries"},
       {"[1, 0, 1, 1.0]", "[1, \"0\", 1, 1.0]",
        "mdp.json: transitions[4][1]: must be a number, got the string \"0\""},
       {"\"theta\": [0.5, -0.5]", "\"theta\": [0.5]",
        "mdp.json: theta must have 2 entries, one per feature column, got 1"},
       {"\"start\": [1, 0]", "\"start\": [1, 0], \"start\": [0, 1]",
        "mdp.json: start: key given twice (each key once)"},
       {"\"transitions\": [", "\"transitions\": {\"a\": 1}, \"unused\": [",
        "mdp.json: unused: unknown key (the keys are states, actions, gamma, transitions, "
        "costs, start, features, theta, terminal)"}});
  EXPECT_EQ(ErrorOf(R"({"states": 1, "actions": 1, "gamma": 0.5, "transitions": {"a": 1},
                        "costs": [[1]], "start": [1], "features": [[1]]})"),
            "mdp.json: transitions: must be an array, got an object");
}

}  // namespace mdp_file_test
}  // namespace natgrad
