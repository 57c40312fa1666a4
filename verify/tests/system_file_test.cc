#include "natgrad/io/system_file.h"

#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"

namespace natgrad {
namespace {

constexpr char kValid[] = R"({
  "A": [[0.9, 0.1], [0, 0.8]], "B": [[0], [1]], "Q": [[1, 0], [0, 2]], "R": [[0.5]],
  "Sigma0": [[0.1, 0], [0, 0.1]], "SigmaT": [[0.01, 0], [0, 0.01]], "mu0": [1, -1],
  "gamma": 0.9, "sigma_min": 0.05 })";

std::string ErrorOf(const std::string& text) {
  std::istringstream in(text);
  try {
    ParseSystemFile(in, "sys.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(SystemFile, ParsesEveryField) {
  std::istringstream in(kValid);
  const SystemFile file = ParseSystemFile(in, "sys.json");
  EXPECT_EQ(file.system.A()(0, 1), 0.1);
  EXPECT_EQ(file.system.B()(1, 0), 1.0);
  EXPECT_EQ(file.system.Q()(1, 1), 2.0);
  EXPECT_EQ(file.system.R()(0, 0), 0.5);
  EXPECT_EQ(file.system.mu0(), Eigen::Vector2d(1, -1));
  EXPECT_EQ(file.system.gamma(), 0.9);
  EXPECT_EQ(file.sigma_min, 0.05);
}

TEST(SystemFile, TheDocumentedCartPoleExampleIsThePapersCartPole) {
  // Provenance: docs/examples/cartpole.json, read from the source tree (tests run there).
  const SystemFile file = ReadSystemFile("docs/examples/cartpole.json");
  const LinearQuadraticSystem paper = CartPole();
  EXPECT_TRUE(file.system.A().isApprox(paper.A(), 1e-15));
  EXPECT_TRUE(file.system.B().isApprox(paper.B(), 1e-15));
  EXPECT_EQ(file.system.Q(), paper.Q());
  EXPECT_EQ(file.system.SigmaT(), paper.SigmaT());
  EXPECT_EQ(file.sigma_min, kPaperSigmaMin);
}

TEST(SystemFile, ErrorsNameTheSourceTheFieldAndTheRule) {
  EXPECT_EQ(ErrorOf(Replace(kValid, "\"gamma\": 0.9,", "")), "sys.json: gamma: required key is missing");
  EXPECT_EQ(ErrorOf(Replace(kValid, "\"gamma\"", "\"gama\"")), "sys.json: gama: unknown key");
  EXPECT_EQ(ErrorOf(Replace(kValid, "[0, 0.8]", "[0]")),
            "sys.json: A: rows must have equal length, row 0 has 2 entries, row 1 has 1");
  EXPECT_EQ(ErrorOf(Replace(kValid, "0.8", "\"x\"")),
            "sys.json: A[1][1]: must be a number, got \"x\"");
  EXPECT_EQ(ErrorOf(Replace(kValid, "\"mu0\": [1, -1]", "\"mu0\": [1, -1, 3]")),
            "sys.json: mu0 must be 2x1, got 3x1");
  EXPECT_NE(ErrorOf("{ \"A\": [1, ").find("sys.json: malformed JSON at line"), std::string::npos);
  EXPECT_EQ(ErrorOf(Replace(kValid, "\"R\": [[0.5]]", "\"R\": [[-0.5]]")).find("sys.json: R must be positive definite"), 0u);
}

TEST(SystemFile, MissingFileIsReported) {
  EXPECT_THROW(ReadSystemFile("/nonexistent/system.json"), std::invalid_argument);
}

}  // namespace
}  // namespace natgrad
