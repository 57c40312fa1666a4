#include "natgrad/io/json_writer.h"

#include <limits>
#include <sstream>

#include <gtest/gtest.h>

namespace natgrad {
namespace {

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
            "{\n  \"name\": \"a \\\"quoted\\\"\\n\",\n  \"x\": 0.10000000000000001,\n"
            "  \"n\": 3,\n  \"v\": [1, 2],\n  \"M\": [[1, 0.5], [-2, 9.9999999999999995e-21]],\n"
            "  \"missing\": null,\n  \"nan\": null,\n  \"inner\": {\n    \"ok\": true\n  }\n}\n");
}

}  // namespace
}  // namespace natgrad
