#include "natgrad/io/system_file.h"

#include <stdexcept>
#include <vector>

#include "natgrad/io/json_reader.h"

namespace natgrad {
namespace {

SystemFile FromTree(const JsonTree& root) {
  RequireKnownKeys(root, {"A", "B", "Q", "R", "Sigma0", "SigmaT", "mu0", "gamma", "sigma_min"});
  const std::vector<double> mu0 = ParseJsonArray(RequireKey(root, "mu0"), "mu0");
  return SystemFile{
      LinearQuadraticSystem(ParseJsonMatrix(RequireKey(root, "A"), "A"),
                            ParseJsonMatrix(RequireKey(root, "B"), "B"),
                            ParseJsonMatrix(RequireKey(root, "Q"), "Q"),
                            ParseJsonMatrix(RequireKey(root, "R"), "R"),
                            ParseJsonMatrix(RequireKey(root, "Sigma0"), "Sigma0"),
                            ParseJsonMatrix(RequireKey(root, "SigmaT"), "SigmaT"),
                            Eigen::Map<const Eigen::VectorXd>(mu0.data(), mu0.size()),
                            ParseJsonNumber(RequireKey(root, "gamma"), "gamma")),
      ParseJsonNumber(RequireKey(root, "sigma_min"), "sigma_min")};
}

}  // namespace

SystemFile ParseSystemFile(std::istream& in, const std::string& source) {
  return ParseJsonDocument(in, source, FromTree);
}

SystemFile ReadSystemFile(const std::string& path) { return ReadJsonFile(path, "system file", FromTree); }

}  // namespace natgrad
