#include "natgrad/io/system_file.h"

#include <fstream>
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
  const JsonTree root = ReadJson(in, source);
  try {
    return FromTree(root);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

SystemFile ReadSystemFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the system file");
  return ParseSystemFile(in, path);
}

}  // namespace natgrad
