#include "natgrad/io/system_file.h"

#include <stdexcept>
#include <vector>

#include "natgrad/io/json_reader.h"

namespace natgrad {
namespace {

SystemFile FromJson(const JsonValue& document) {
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
  return ParseJson(ReadWholeStream(in, source), source, FromJson);
}

SystemFile ReadSystemFile(const std::string& path) {
  return ParseJson(ReadWholeFile(path, "system file"), path, FromJson);
}

}  // namespace natgrad
