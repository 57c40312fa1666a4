#include "app/report/ctest_junit.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <pugixml.hpp>

namespace natgrad::app::report {
namespace {

// A whole attribute value as a number, or nothing.
template <typename Number>
bool ParseWhole(std::string_view text, Number& value) {
  const std::from_chars_result end = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && end.ec == std::errc() && end.ptr == text.data() + text.size();
}

}  // namespace

SuiteResults ReadCtestJunit(const std::string& path) {
  const auto refuse = [&path](const std::string& rule) {
    throw std::invalid_argument(path + ": not a CTest JUnit file: " + rule);
  };
  // pugixml reads a directory as a file it cannot allocate ("Could not allocate memory").
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw std::invalid_argument(path + ": cannot read a CTest JUnit file: it is a directory");
  }
  // pugixml's parser is iterative: no nesting depth can exhaust the stack.
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_file(path.c_str());
  if (!parsed) {
    throw std::invalid_argument(
        path + ": cannot read a CTest JUnit file: " + parsed.description() +
        (parsed.status == pugi::status_file_not_found || parsed.status == pugi::status_io_error
             ? std::string()
             : " at byte " + std::to_string(parsed.offset)));
  }
  int roots = 0;
  for (const pugi::xml_node node : document.children()) roots += node.type() == pugi::node_element;
  const pugi::xml_node suite = document.child("testsuite");
  if (roots != 1 || !suite) refuse("no <testsuite> element at the top, or more than one root");

  SuiteResults r;
  const pugi::xml_attribute time = suite.attribute("time");
  if (time &&
      !(ParseWhole(time.value(), r.seconds) && std::isfinite(r.seconds) && r.seconds >= 0.0)) {
    refuse(std::string("<testsuite time=\"") + time.value() +
           "\">: must be a finite number of seconds >= 0");
  }
  for (const pugi::xml_node test : suite.children("testcase")) {
    ++r.tests;
    const std::string_view status = test.attribute("status").value();
    if (status == "run") {
      ++(test.child("failure") ? r.failed : r.passed);
    } else if (status == "fail") {
      ++r.failed;
    } else if (status == "notrun" || status == "disabled") {
      ++r.not_run;
    } else {
      refuse("<testcase> " + std::to_string(r.tests) + " has status \"" + std::string(status) +
             "\", not one of CTest's (run, fail, notrun, disabled)");
    }
  }
  if (r.tests == 0) refuse("no <testcase>: an empty suite shows nothing");
  const pugi::xml_attribute declared = suite.attribute("tests");
  int count = 0;
  if (declared && !(ParseWhole(declared.value(), count) && count == r.tests)) {
    refuse(std::string("<testsuite tests=\"") + declared.value() + "\"> but " +
           std::to_string(r.tests) + " <testcase> elements (a truncated or edited file)");
  }
  return r;
}

}  // namespace natgrad::app::report
