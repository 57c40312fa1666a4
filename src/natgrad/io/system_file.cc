#include "natgrad/io/system_file.h"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

namespace natgrad {
namespace {

using boost::property_tree::ptree;

constexpr std::array<std::string_view, 9> kKeys = {"A",      "B",   "Q",     "R",        "Sigma0",
                                                   "SigmaT", "mu0", "gamma", "sigma_min"};

double ParseNumber(const ptree& node, const std::string& field) {
  if (!node.empty()) throw std::invalid_argument(field + ": must be a number, got an array");
  const std::string& text = node.data();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw std::invalid_argument(field + ": must be a number, got \"" + text + "\"");
  }
  return v;
}

std::vector<double> ParseArray(const ptree& node, const std::string& field) {
  if (node.empty()) throw std::invalid_argument(field + ": must be a non-empty array");
  std::vector<double> values;
  int index = 0;
  for (const auto& [key, child] : node) {
    if (!key.empty()) throw std::invalid_argument(field + ": must be an array, got an object");
    values.push_back(ParseNumber(child, field + "[" + std::to_string(index++) + "]"));
  }
  return values;
}

Eigen::MatrixXd ParseMatrix(const ptree& node, const std::string& field) {
  if (node.empty()) throw std::invalid_argument(field + ": must be a non-empty array of rows");
  std::vector<std::vector<double>> rows;
  for (const auto& [key, child] : node) {
    if (!key.empty()) throw std::invalid_argument(field + ": must be an array, got an object");
    rows.push_back(ParseArray(child, field + "[" + std::to_string(rows.size()) + "]"));
    if (rows.back().size() != rows.front().size()) {
      throw std::invalid_argument(field + ": rows must have equal length, row 0 has " +
                                  std::to_string(rows.front().size()) + " entries, row " +
                                  std::to_string(rows.size() - 1) + " has " +
                                  std::to_string(rows.back().size()));
    }
  }
  Eigen::MatrixXd M(rows.size(), rows.front().size());
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = rows[i][j];
  }
  return M;
}

const ptree& Require(const ptree& root, std::string_view key) {
  const auto it = root.find(std::string(key));
  if (it == root.not_found()) {
    throw std::invalid_argument(std::string(key) + ": required key is missing");
  }
  return it->second;
}

SystemFile FromTree(const ptree& root) {
  for (const auto& [key, child] : root) {
    bool known = false;
    for (std::string_view k : kKeys) known = known || key == k;
    if (!known) throw std::invalid_argument(key + ": unknown key");
  }
  const std::vector<double> mu0 = ParseArray(Require(root, "mu0"), "mu0");
  return SystemFile{
      LinearQuadraticSystem(ParseMatrix(Require(root, "A"), "A"),
                            ParseMatrix(Require(root, "B"), "B"),
                            ParseMatrix(Require(root, "Q"), "Q"),
                            ParseMatrix(Require(root, "R"), "R"),
                            ParseMatrix(Require(root, "Sigma0"), "Sigma0"),
                            ParseMatrix(Require(root, "SigmaT"), "SigmaT"),
                            Eigen::Map<const Eigen::VectorXd>(mu0.data(), mu0.size()),
                            ParseNumber(Require(root, "gamma"), "gamma")),
      ParseNumber(Require(root, "sigma_min"), "sigma_min")};
}

}  // namespace

SystemFile ParseSystemFile(std::istream& in, const std::string& source) {
  ptree root;
  try {
    boost::property_tree::read_json(in, root);
  } catch (const boost::property_tree::json_parser_error& e) {
    throw std::invalid_argument(source + ": malformed JSON at line " + std::to_string(e.line()) +
                                ": " + e.message());
  }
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
