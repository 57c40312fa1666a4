#include "natgrad/io/system_file.h"

#include <stdexcept>
#include <vector>

#include "natgrad/io/json_reader.h"
#include "natgrad/io/json_writer.h"

namespace natgrad {
namespace {

SystemFile SystemFileFromJson(const JsonValue& document) {
  const JsonObject root =
      document.Object({"A", "B", "Q", "R", "Sigma0", "SigmaT", "mu0", "gamma", "sigma_min"});
  const std::vector<double> mu0 = root.Require("mu0").Numbers();
  return SystemFile{
      LinearQuadraticSystem(root.Require("A").Matrix(), root.Require("B").Matrix(),
                            root.Require("Q").Matrix(), root.Require("R").Matrix(),
                            root.Require("Sigma0").Matrix(), root.Require("SigmaT").Matrix(),
                            Eigen::Map<const Eigen::VectorXd>(mu0.data(), mu0.size()),
                            root.Require("gamma").Number()),
      root.Require("sigma_min").Number()};
}

}  // namespace

SystemFile ParseSystemFile(std::istream& in, const std::string& source) {
  return ParseJson(ReadWholeStream(in, source, {"system file", kMaxSystemFileBytes}), source,
                   SystemFileFromJson);
}

SystemFile ReadSystemFile(const std::string& path) {
  return ParseJson(ReadWholeFile(path, {"system file", kMaxSystemFileBytes}), path,
                   SystemFileFromJson);
}

void WriteSystemFile(std::ostream& out, const LinearQuadraticSystem& system, double sigma_min) {
  JsonWriter json(out);
  json.BeginObject();
  json.Key("A").Value(system.A()).Key("B").Value(system.B());
  json.Key("Q").Value(system.Q()).Key("R").Value(system.R());
  json.Key("Sigma0").Value(system.Sigma0()).Key("SigmaT").Value(system.SigmaT());
  json.Key("mu0").Value(system.mu0()).Key("gamma").Value(system.gamma());
  json.Key("sigma_min").Value(sigma_min);
  json.EndObject();
}

}  // namespace natgrad
