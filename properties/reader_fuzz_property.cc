// Structured fuzzing of every input reader: RapidCheck mutates valid documents (the system
// file, the MDP file, a CTest JUnit file) by byte edits, deletions, duplications, inserted
// tokens (extreme numbers, wrong types, deep nesting) and by replacing one number with an
// extreme value, which keeps the structure and so reaches the semantic checks. Each mutant is
// read, and when it reads, its references are computed as the CLI would. The property: every
// outcome is a success or std::invalid_argument (the CLI's exit 0 or 2) — never another
// exception (exit 1), a crash or a hang (the suite runs these under ASan and UBSan too).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "app/report/paper_section.h"
#include "natgrad/io/mdp_file.h"
#include "natgrad/io/system_file.h"
#include "natgrad/reference/discounted_lq_reference.h"
#include "natgrad/reference/finite_horizon_lq_reference.h"
#include "natgrad/reference/finite_mdp_reference.h"
#include "natgrad/reference/riccati_equation.h"

namespace natgrad::properties {
namespace {

// Provenance: docs/examples/cartpole.json and two_state_mdp.json, and the shape of
// `ctest --output-junit`.
constexpr char kSystem[] = R"({"A": [[1, 0.0166], [0, 1]], "B": [[0], [0.0166]],
 "Q": [[1.25, 0], [0, 1]], "R": [[0.01]], "Sigma0": [[0.1, 0], [0, 0.1]],
 "SigmaT": [[0.001, 0], [0, 0.001]], "mu0": [0, 0], "gamma": 0.95, "sigma_min": 0.1})";
constexpr char kMdp[] = R"({"states": 2, "actions": 2, "gamma": 0.9,
 "transitions": [[0, 0, 0, 0.9], [0, 0, 1, 0.1], [0, 1, 1, 0.8], [0, 1, 0, 0.2],
                 [1, 0, 1, 1.0], [1, 1, 0, 1.0]],
 "costs": [[1, 2], [0, 3]], "start": [1, 0],
 "features": [[0, 0], [1, 0], [0, 0], [0, 1]], "theta": [0.5, -0.5]})";
constexpr char kJunit[] = R"(<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="natgrad" tests="2" failures="1" time="1.5">
  <testcase name="a" classname="a" time="0.5" status="run"/>
  <testcase name="b" classname="b" time="1.0" status="fail"><failure message="x"/></testcase>
</testsuite>)";

const std::vector<std::string> kTokens = {"1e400",
                                          "1e-400",
                                          "-0",
                                          "\"1\"",
                                          "null",
                                          "true",
                                          "{}",
                                          "[]",
                                          "99999999999999999999",
                                          "NaN",
                                          "-1",
                                          "2.5",
                                          "1e308",
                                          "5e-324",
                                          "\"states\": 7,",
                                          ",",
                                          "]",
                                          "}",
                                          "\"",
                                          "\\u0000",
                                          "<testcase status=\"run\"/>",
                                          "<!--",
                                          "]]>",
                                          "&amp;",
                                          "<a>",
                                          "</testsuite>",
                                          "\xff\xfe"};
// What a number is replaced by: extreme numbers, and values of the wrong type.
const std::vector<std::string> kReplacements = {
    "0",    "-1", "1e308", "-1e308", "5e-324", "1e-400", "99999999", "100000001", "2.5",
    "1e15", "-0", "\"1\"", "null",   "true",   "[1]",    "{}",       "[]",        "[[1, 2]]"};

// Positions of the numbers in a document (maximal runs of number characters).
std::vector<std::pair<std::size_t, std::size_t>> Numbers(const std::string& text) {
  std::vector<std::pair<std::size_t, std::size_t>> spans;
  const std::string digits = "0123456789.eE+-";
  for (std::size_t i = 0; i < text.size();) {
    if (std::isdigit(static_cast<unsigned char>(text[i])) || text[i] == '-') {
      const std::size_t end = std::min(text.find_first_not_of(digits, i), text.size());
      spans.emplace_back(i, end - i);
      i = end;
    } else {
      ++i;
    }
  }
  return spans;
}

// One mutation of `text`, chosen by RapidCheck.
std::string Mutate(std::string text) {
  // Half of the mutations replace a number: those documents mostly stay readable and so
  // exercise the semantic checks and the references, not only the syntax.
  const int kind = *rc::gen::weightedElement<int>({{1, 0}, {1, 1}, {1, 2}, {1, 3}, {1, 4}, {5, 5}});
  const std::size_t at = *rc::gen::inRange<std::size_t>(0, text.size() + 1);
  const std::size_t length = *rc::gen::inRange<std::size_t>(0, 40);
  switch (kind) {
    case 0:  // overwrite one byte
      if (at < text.size())
        text[at] = *rc::gen::elementOf(std::string("[]{}\",:0-9e.x \n\0\x80", 18));
      break;
    case 1:  // delete a range
      text.erase(at, length);
      break;
    case 2:  // duplicate a range in place
      text.insert(at, text.substr(at, length));
      break;
    case 3:  // insert a token
      text.insert(at, *rc::gen::elementOf(kTokens));
      break;
    case 4: {  // deep nesting, balanced or not
      const std::size_t depth = *rc::gen::element<std::size_t>(31, 33, 1000, 100000);
      const bool balanced = *rc::gen::arbitrary<bool>();
      text.insert(at, std::string(depth, '[') + (balanced ? std::string(depth, ']') : ""));
      break;
    }
    default: {  // one number replaced by an extreme or mistyped value: still valid JSON
      const auto spans = Numbers(text);
      if (spans.empty()) break;
      const auto [start, size] = spans[*rc::gen::inRange<std::size_t>(0, spans.size())];
      text.replace(start, size, *rc::gen::elementOf(kReplacements));
    }
  }
  return text;
}

std::string Mutant(const char* valid) {
  std::string text = valid;
  const int mutations = *rc::gen::inRange(1, 4);
  for (int i = 0; i < mutations; ++i) text = Mutate(std::move(text));
  return text;
}

// Runs `read` and reports any outcome other than success or std::invalid_argument.
template <typename Read>
void RequireSuccessOrRefusal(const std::string& document, Read read) {
  try {
    read();
    RC_TAG("read and computed");  // RapidCheck prints the mix of outcomes
  } catch (const std::invalid_argument&) {
    RC_TAG("refused");  // exit 2
  } catch (const std::exception& e) {
    RC_FAIL(std::string("not a refusal (") + typeid(e).name() + "): " + e.what() +
            "\non the document:\n" + document);
  }
}

RC_GTEST_PROP(ReaderFuzz, SystemFileReadsOrRefuses, ()) {
  const std::string document = Mutant(kSystem);
  RequireSuccessOrRefusal(document, [&] {
    std::istringstream in(document);
    const SystemFile file = ParseSystemFile(in, "fuzz.json");
    const Eigen::Index n = file.system.state_dim(), m = file.system.action_dim();
    const GaussianLinearPolicy policy =
        GaussianLinearPolicy::FromTheta(Eigen::VectorXd::Zero(m * n + m), n, m, file.sigma_min);
    const reference::FiniteHorizonLqReference finite(file.system, policy, 5);
    finite.NaturalGradient();
    if (file.system.gamma() < 1.0) reference::SolveDiscountedRiccati(file.system);
    const reference::DiscountedLqReference infinite(file.system, policy);
    infinite.NaturalGradient();
  });
}

RC_GTEST_PROP(ReaderFuzz, MdpFileReadsOrRefuses, ()) {
  const std::string document = Mutant(kMdp);
  RequireSuccessOrRefusal(document, [&] {
    std::istringstream in(document);
    const MdpFile file = ParseMdpFile(in, "fuzz.json");
    const reference::FiniteMdpReference ref(file.mdp, file.policy);
    ref.NaturalGradient();
  });
}

RC_GTEST_PROP(ReaderFuzz, JunitFileReadsOrRefuses, ()) {
  const std::string document = Mutant(kJunit);
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("natgrad_fuzz_" + std::to_string(getpid()) + ".xml");
  std::ofstream(path, std::ios::binary) << document;
  RequireSuccessOrRefusal(document, [&] { app::report::ReadCtestJunit(path.string()); });
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace natgrad::properties
