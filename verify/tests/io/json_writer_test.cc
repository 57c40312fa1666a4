#include "natgrad/io/json_writer.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace natgrad {
namespace json_writer_test {

TEST(JsonWriter, WritesArraysOfObjectsAndEmptyContainers) {
  std::ostringstream out;
  JsonWriter json(out);
  json.BeginObject().Key("list").BeginArray();
  json.BeginObject().Key("a").Value(1).EndObject();
  json.BeginObject().EndObject();
  json.EndArray().Key("none").BeginArray().EndArray().EndObject();
  EXPECT_EQ(out.str(),
            "{\n  \"list\": [\n    {\n      \"a\": 1\n    },\n    {}\n  ],\n"
            "  \"none\": []\n}\n");
}

TEST(JsonWriter, WritesNestedObjectsNumbersAndMatrices) {
  std::ostringstream out;
  JsonWriter json(out);
  Eigen::Matrix2d M;
  M << 1, 0.5, -2, 1e-20;
  json.BeginObject()
      .Key("name")
      .Value("a \"quoted\"\n")
      .Key("x")
      .Value(0.1)
      .Key("n")
      .Value(3)
      .Key("v")
      .Value(Eigen::VectorXd(Eigen::Vector2d(1, 2)))
      .Key("M")
      .Value(Eigen::MatrixXd(M))
      .Key("missing")
      .Null()
      .Key("nan")
      .Value(std::numeric_limits<double>::quiet_NaN())
      .Key("inner")
      .BeginObject()
      .Key("ok")
      .Value(true)
      .EndObject()
      .EndObject();
  EXPECT_EQ(out.str(),
            "{\n  \"name\": \"a \\\"quoted\\\"\\n\",\n  \"x\": 0.1,\n"
            "  \"n\": 3,\n  \"v\": [1, 2],\n  \"M\": [[1, 0.5], [-2, 1e-20]],\n"
            "  \"missing\": null,\n  \"nan\": null,\n  \"inner\": {\n    \"ok\": true\n  }\n}\n");
}

TEST(JsonWriter, EveryFiniteDoubleReadsBackExactly) {
  // The shortest form of std::to_chars against strtod, on 10⁵ random bit patterns (subnormals,
  // huge and tiny magnitudes, both signs) and the extremes.
  std::mt19937_64 engine(7);
  std::vector<double> values = {std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(), -0.0, 1.0 / 3.0};
  while (values.size() < 100000) {
    const double v = std::bit_cast<double>(engine());
    if (std::isfinite(v)) values.push_back(v);
  }
  std::ostringstream out;
  JsonWriter(out).Value(Eigen::VectorXd(
      Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()))));
  std::string text = out.str();
  char* cursor = text.data() + 1;  // after '['
  for (std::size_t i = 0; i < values.size(); ++i) {
    char* end = nullptr;
    const double back = std::strtod(cursor, &end);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(values[i]))
        << "entry " << i << ": " << std::string(cursor, end);
    cursor = end + 2;  // ", "
  }
}

}  // namespace json_writer_test
}  // namespace natgrad
