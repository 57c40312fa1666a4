// Strict readers of JSON values parsed by Boost.PropertyTree (which keeps numbers as text):
// every error names the field (with its index path, e.g. "A[1][0]") and the rule it broke.
#ifndef NATGRAD_IO_JSON_READER_H_
#define NATGRAD_IO_JSON_READER_H_

#include <initializer_list>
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

// @throws std::invalid_argument naming the first key of `root` not in `allowed`.
void RequireKnownKeys(const JsonTree& root, std::initializer_list<std::string_view> allowed);
// @throws std::invalid_argument "<key>: required key is missing".
const JsonTree& RequireKey(const JsonTree& root, std::string_view key);

double ParseJsonNumber(const JsonTree& node, const std::string& field);
std::vector<double> ParseJsonArray(const JsonTree& node, const std::string& field);
Eigen::MatrixXd ParseJsonMatrix(const JsonTree& node, const std::string& field);  // rows

}  // namespace natgrad

#endif  // NATGRAD_IO_JSON_READER_H_
