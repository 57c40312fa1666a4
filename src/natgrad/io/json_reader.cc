#include "natgrad/io/json_reader.h"

#include <cerrno>
#include <cstdlib>
#include <stdexcept>

#include <boost/property_tree/json_parser.hpp>

namespace natgrad {

JsonTree ReadJson(std::istream& in, const std::string& source) {
  JsonTree root;
  try {
    boost::property_tree::read_json(in, root);
  } catch (const boost::property_tree::json_parser_error& e) {
    throw std::invalid_argument(source + ": malformed JSON at line " + std::to_string(e.line()) +
                                ": " + e.message());
  }
  return root;
}

void RequireKnownKeys(const JsonTree& root, std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, child] : root) {
    bool known = false;
    for (std::string_view k : allowed) known = known || key == k;
    if (!known) throw std::invalid_argument(key + ": unknown key");
  }
}

const JsonTree& RequireKey(const JsonTree& root, std::string_view key) {
  const auto it = root.find(std::string(key));
  if (it == root.not_found()) {
    throw std::invalid_argument(std::string(key) + ": required key is missing");
  }
  return it->second;
}

double ParseJsonNumber(const JsonTree& node, const std::string& field) {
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

std::vector<double> ParseJsonArray(const JsonTree& node, const std::string& field) {
  if (node.empty()) throw std::invalid_argument(field + ": must be a non-empty array");
  std::vector<double> values;
  int index = 0;
  for (const auto& [key, child] : node) {
    if (!key.empty()) throw std::invalid_argument(field + ": must be an array, got an object");
    values.push_back(ParseJsonNumber(child, field + "[" + std::to_string(index++) + "]"));
  }
  return values;
}

Eigen::MatrixXd ParseJsonMatrix(const JsonTree& node, const std::string& field) {
  if (node.empty()) throw std::invalid_argument(field + ": must be a non-empty array of rows");
  std::vector<std::vector<double>> rows;
  for (const auto& [key, child] : node) {
    if (!key.empty()) throw std::invalid_argument(field + ": must be an array, got an object");
    rows.push_back(ParseJsonArray(child, field + "[" + std::to_string(rows.size()) + "]"));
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

}  // namespace natgrad
