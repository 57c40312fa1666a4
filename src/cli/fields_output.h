// The key–value output shared by the `reference` commands: one list of named fields, written
// either as a JSON object (--json) or as "key: value" text, in the same order.
#ifndef NATGRAD_CLI_FIELDS_OUTPUT_H_
#define NATGRAD_CLI_FIELDS_OUTPUT_H_

#include <cstddef>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace natgrad::cli {

using Field =
    std::variant<std::nullptr_t, double, long long, std::string, Eigen::VectorXd, Eigen::MatrixXd>;
using Fields = std::vector<std::pair<std::string, Field>>;

void WriteFields(const Fields& fields, bool json, std::ostream& out);

}  // namespace natgrad::cli

#endif  // NATGRAD_CLI_FIELDS_OUTPUT_H_
