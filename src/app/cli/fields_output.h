// The key–value output shared by the `reference` commands: one list of named fields, written
// either as a JSON object (--json) or as "key: value" text, in the same order.
#ifndef NATGRAD_APP_CLI_FIELDS_OUTPUT_H_
#define NATGRAD_APP_CLI_FIELDS_OUTPUT_H_

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <Eigen/Core>

namespace natgrad::app::cli {

using Field =
    std::variant<std::nullptr_t, double, long long, std::string, Eigen::VectorXd, Eigen::MatrixXd>;
using Fields = std::vector<std::pair<std::string, Field>>;

// The fields named in `names` (comma-separated, "J,grad"), in the order computed; all fields
// if `names` is empty, so that the output is only as large as what was asked.
// @throws std::invalid_argument "--fields: unknown field 'x'; known: …" for a name not among
//   them, or for an empty name; "<key>: not finite: …" if a selected number is inf or NaN.
Fields SelectFields(Fields fields, const std::optional<std::string>& names);

void WriteFields(const Fields& fields, bool json, std::ostream& out);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_FIELDS_OUTPUT_H_
