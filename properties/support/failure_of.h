// A property's negative control: RapidCheck's run of a property that must fail, with the
// failure's description and the printed counterexample (the shrunk case).
#ifndef NATGRAD_PROPERTIES_SUPPORT_FAILURE_OF_H_
#define NATGRAD_PROPERTIES_SUPPORT_FAILURE_OF_H_

#include <string>

#include <gtest/gtest.h>
#include <rapidcheck.h>

namespace natgrad::properties {

struct Failure {
  std::string description;
  std::string counterexample;
};

// A GoogleTest failure, and an empty Failure, if the property passes.
template <class Property>
Failure FailureOf(Property property) {
  const rc::detail::TestResult result = rc::detail::checkTestable(property);
  rc::detail::FailureResult failure;
  if (!result.match(failure)) {
    ADD_FAILURE() << "the property did not fail";
    return {};
  }
  std::string shown;
  for (const auto& [type, value] : failure.counterExample) shown += value + "\n";
  return {failure.description, shown};
}

}  // namespace natgrad::properties

#endif  // NATGRAD_PROPERTIES_SUPPORT_FAILURE_OF_H_
