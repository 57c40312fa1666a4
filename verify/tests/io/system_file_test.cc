#include "natgrad/io/system_file.h"

#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "natgrad/model/cart_pole.h"
#include "support/document_errors.h"
#include "support/refusal.h"

namespace natgrad {
namespace system_file_test {

constexpr char kValid[] = R"({
  "A": [[0.9, 0.1], [0, 0.8]], "B": [[0], [1]], "Q": [[1, 0], [0, 2]], "R": [[0.5]],
  "Sigma0": [[0.1, 0], [0, 0.1]], "SigmaT": [[0.01, 0], [0, 0.01]], "mu0": [1, -1],
  "gamma": 0.9, "sigma_min": 0.05 })";

std::string ErrorOf(const std::string& text) {
  return testing::ErrorOf(&ParseSystemFile, text, "sys.json");
}

using testing::ExpectRefusals;
using testing::Replace;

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

TEST(SystemFile, WhatIsWrittenReadsBackBitForBit) {
  // The cart-pole's A and B are products of irrational steps: no entry is short in decimal.
  const LinearQuadraticSystem paper = CartPole();
  std::ostringstream out;
  WriteSystemFile(out, paper, kPaperSigmaMin);
  std::istringstream in(out.str());
  const SystemFile file = ParseSystemFile(in, "written.json");
  EXPECT_EQ(file.system.A(), paper.A());
  EXPECT_EQ(file.system.B(), paper.B());
  EXPECT_EQ(file.system.Q(), paper.Q());
  EXPECT_EQ(file.system.R(), paper.R());
  EXPECT_EQ(file.system.Sigma0(), paper.Sigma0());
  EXPECT_EQ(file.system.SigmaT(), paper.SigmaT());
  EXPECT_EQ(file.system.mu0(), paper.mu0());
  EXPECT_EQ(file.system.gamma(), paper.gamma());
  EXPECT_EQ(file.sigma_min, kPaperSigmaMin);
}

TEST(SystemFile, ErrorsNameTheSourceTheFieldAndTheRule) {
  ExpectRefusals(
      &ParseSystemFile, kValid, "sys.json",
      {{"\"gamma\": 0.9,", "", "sys.json: gamma: required key is missing"},
       {"\"gamma\"", "\"gama\"",
        "sys.json: gama: unknown key (the keys are A, B, Q, R, Sigma0, SigmaT, mu0, gamma, "
        "sigma_min)"},
       {"[0, 0.8]", "[0]",
        "sys.json: A: rows must have equal length, row 0 has 2 entries, row 1 has 1"},
       {"0.8", "\"x\"", "sys.json: A[1][1]: must be a number, got the string \"x\""},
       {"\"mu0\": [1, -1]", "\"mu0\": [1, -1, 3]", "sys.json: mu0 must be 2x1, got 3x1"}});
  EXPECT_EQ(ErrorOf("{ \"A\": [1, \n ]}").find("sys.json: malformed JSON at line 2, column 2: "),
            0u);
  EXPECT_EQ(ErrorOf(Replace(kValid, "\"R\": [[0.5]]", "\"R\": [[-0.5]]"))
                .find("sys.json: R must be positive definite"),
            0u);
}

TEST(SystemFile, TypesAreStrictAndKeysUnique) {
  // A number in quotes is a string; a repeated key is refused, not resolved either way.
  ExpectRefusals(
      &ParseSystemFile, kValid, "sys.json",
      {{"\"gamma\": 0.9", "\"gamma\": \"0.9\"",
        "sys.json: gamma: must be a number, got the string \"0.9\""},
       {"\"gamma\": 0.9", "\"gamma\": 0.9, \"gamma\": 0.5",
        "sys.json: gamma: key given twice (each key once)"},
       {"\"mu0\": [1, -1]", "\"mu0\": [true, -1]", "sys.json: mu0[0]: must be a number, got true"},
       // 1e-400 is a valid JSON number that rounds to 0 (here Q's off-diagonal entry).
       {"\"Q\": [[1, 0]", "\"Q\": [[1, 1e-400]", ""}});
  EXPECT_EQ(ErrorOf(std::string(1, '[') + kValid + "]"),  // GCC 12 warns falsely on "[" + string
            "sys.json: the document: must be a JSON object, got an array");
  EXPECT_EQ(ErrorOf(""), "sys.json: malformed JSON: the file is empty");
}

TEST(SystemFile, NumbersNoDoubleOrIntegerHoldsAreNamedInPlainWords) {
  // The parsers had said "[json.exception.out_of_range.406] number overflow parsing '1e309'"
  // and "Problem while parsing a number" (2⁶⁴); the place is found past strings that hold
  // number-like text.
  ExpectRefusals(
      &ParseSystemFile, kValid, "sys.json",
      {{"\"gamma\": 0.9", "\"gamma\": 1e309",
        "sys.json: unreadable number at line 4, column 12: 1e309 lies past the range of double "
        "precision (magnitudes up to 1.8e308)"},
       {"[1, -1]", "[18446744073709551616, -1]",
        "sys.json: unreadable number at line 3, column 77: 18446744073709551616 is a whole number "
        "past 64 bits (they lie in [-9223372036854775808, 18446744073709551615]; write larger "
        "ones with an exponent, e.g. 1.8e19)"},
       {"[1, -1]", "[1, -9223372036854775809]",
        "sys.json: unreadable number at line 3, column 80: -9223372036854775809 is a whole number "
        "past 64 bits (they lie in [-9223372036854775808, 18446744073709551615]; write larger "
        "ones with an exponent, e.g. 1.8e19)"},
       // The largest of each kind still reads (and is then judged by the field's own rule).
       {"[1, -1]", "[18446744073709551615, -9223372036854775808]", ""}});
  // Literals that are not numbers at all are syntax errors, not numbers past a range; one
  // whose readable prefix overflows is named by that prefix.
  for (const char* broken : {"-", "--5"}) {
    EXPECT_EQ(
        ErrorOf(std::string("{\"A\": [") + broken + "]}").find("sys.json: malformed JSON at "), 0u)
        << broken;
  }
  EXPECT_EQ(ErrorOf("{\"A\": [1e999.5e]}"),
            "sys.json: unreadable number at line 1, column 8: 1e999 lies past the range of double "
            "precision (magnitudes up to 1.8e308)");
  EXPECT_EQ(ErrorOf("{\"1e999 \\\" -1e999\": [\n  -2e400]}"),
            "sys.json: unreadable number at line 2, column 3: -2e400 lies past the range of "
            "double precision (magnitudes up to 1.8e308)");
}

TEST(SystemFile, DeepNestingIsRefusedWithoutRecursion) {
  // Provenance: 105 200 brackets crashed the earlier recursive parser (stack overflow).
  for (const std::size_t depth : {33, 5'500, 105'200}) {
    EXPECT_EQ(ErrorOf(std::string(depth, '[') + std::string(depth, ']')),
              "sys.json: malformed JSON: nested deeper than 32 levels (natgrad's formats need 3)")
        << depth;
    EXPECT_EQ(ErrorOf(std::string(depth, '[')).find("sys.json: malformed JSON at line 1, column "),
              0u)
        << depth;
  }
  EXPECT_EQ(ErrorOf(std::string(32, '[') + std::string(32, ']')),
            "sys.json: the document: must be a JSON object, got an array");
}

TEST(SystemFile, UnreadableFilesAreNamedWithTheReason) {
  const auto error = [](const std::string& path) {
    return testing::RefusalOf([&] { ReadSystemFile(path); });
  };
  EXPECT_EQ(error("/nonexistent/system.json"),
            "/nonexistent/system.json: cannot read the system file: No such file or directory");
  EXPECT_EQ(error("/tmp"), "/tmp: cannot read the system file: it is a directory");
}

}  // namespace system_file_test
}  // namespace natgrad
