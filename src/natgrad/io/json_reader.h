// Strict readers of JSON values parsed by Boost.PropertyTree (which keeps numbers as text):
// every error names the field (with its index path, e.g. "A[1][0]") and the rule it broke.
#ifndef NATGRAD_IO_JSON_READER_H_
#define NATGRAD_IO_JSON_READER_H_

#include <fstream>
#include <initializer_list>
#include <stdexcept>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <boost/property_tree/ptree.hpp>

namespace natgrad {

using JsonTree = boost::property_tree::ptree;

// Parses a whole document. @throws std::invalid_argument "<source>: malformed JSON at line N".
JsonTree ReadJson(std::istream& in, const std::string& source);

// Parses the document and converts it with `convert(tree)`; a std::invalid_argument from the
// conversion is rethrown with "<source>: " in front.
template <typename Convert>
auto ParseJsonDocument(std::istream& in, const std::string& source, Convert convert) {
  const JsonTree root = ReadJson(in, source);
  try {
    return convert(root);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(source + ": " + e.what());
  }
}

// The same for a file. @throws std::invalid_argument "<path>: cannot open the <what>".
template <typename Convert>
auto ReadJsonFile(const std::string& path, const std::string& what, Convert convert) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the " + what);
  return ParseJsonDocument(in, path, convert);
}

// @throws std::invalid_argument naming the first key of `root` not in `allowed`.
void RequireKnownKeys(const JsonTree& root, std::initializer_list<std::string_view> allowed);
// @throws std::invalid_argument "<key>: required key is missing".
const JsonTree& RequireKey(const JsonTree& root, std::string_view key);

double ParseJsonNumber(const JsonTree& node, const std::string& field);
std::vector<double> ParseJsonArray(const JsonTree& node, const std::string& field);
Eigen::MatrixXd ParseJsonMatrix(const JsonTree& node, const std::string& field);  // rows

}  // namespace natgrad

#endif  // NATGRAD_IO_JSON_READER_H_
