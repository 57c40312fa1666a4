// The key–value output shared by the `reference` commands: one list of named fields, written
// either as a JSON object (--json) or as "key: value" text, in the same order.
#ifndef NATGRAD_APP_CLI_FIELDS_OUTPUT_H_
#define NATGRAD_APP_CLI_FIELDS_OUTPUT_H_

#include <cstddef>
#include <functional>
#include <memory>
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
// A field is computed only when it is asked for: a quantity that cannot be computed (a
// singular Fisher matrix, an unstabilisable Riccati equation) fails only a run that asks for
// it, and a run asking for J alone pays for J alone.
using LazyFields = std::vector<std::pair<std::string, std::function<Field()>>>;

// A value computed once, on first use, by `make`, and shared by the fields that read it (one
// reference object for J, ∇J and F).
template <typename T>
class Once {
 public:
  explicit Once(std::function<T()> make) : make_(std::move(make)) {}
  const T& operator*() {
    if (!value_) value_.emplace(make_());
    return *value_;
  }
  const T* operator->() { return &**this; }

 private:
  std::function<T()> make_;
  std::optional<T> value_;
};

// A field whose value is already known.
inline std::function<Field()> Known(Field value) {
  return [value = std::move(value)] { return value; };
}

// J, ∇J, F and F⁻¹∇J of a reference (LQ of either horizon, finite MDP), computed on first use.
template <typename Reference>
void AddGradientFields(const std::shared_ptr<Once<Reference>>& ref, LazyFields& fields) {
  fields.emplace_back("J", [ref] { return (*ref)->J(); });
  fields.emplace_back("grad", [ref] { return (*ref)->Gradient(); });
  fields.emplace_back("fisher", [ref] { return (*ref)->Fisher(); });
  fields.emplace_back("natural_gradient", [ref] { return (*ref)->NaturalGradient(); });
}

// The fields named in `names` (comma-separated, "J,grad") computed, in the order given; all
// fields if `names` is empty, so that the output is only as large as what was asked.
// @throws std::invalid_argument "--fields: unknown field 'x'; known: …" for a name not among
//   them, or for an empty name; "<key>: <reason>" if a selected field cannot be computed, or
//   "<key>: not finite: …" if it is inf or NaN.
Fields ComputeFields(const LazyFields& fields, const std::optional<std::string>& names);

void WriteFields(const Fields& fields, bool json, std::ostream& out);

}  // namespace natgrad::app::cli

#endif  // NATGRAD_APP_CLI_FIELDS_OUTPUT_H_
