// natgrad report in quick mode: every file the page refers to is written, summary.json parses
// with the headline numbers, a re-run replaces the report cleanly, a run without gnuplot
// still writes CSV and JSON, and the JUnit reader counts a CTest file.
#include "app/report/report.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <omp.h>
#include <simdjson.h>

#include "app/report/paper_section.h"
#include "app/report/report_directory.h"
#include "support/refusal.h"

namespace natgrad::app::report {
namespace report_test {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("natgrad_report_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string Read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// No staging directory of `dir` is left in its parent.
void ExpectNothingBeside(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir.parent_path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.rfind("." + dir.filename().string() + ".staging-", 0), 0u) << name;
  }
}

ReportResult Quick(const fs::path& dir) {
  std::ostringstream progress;
  ReportOptions o;
  o.out_dir = dir.string();
  o.quick = true;
  return WriteReport(o, progress, false);
}

TEST(Report, WritesEveryFileThePageRefersTo) {
  const fs::path dir = Scratch("files");
  const ReportResult r = Quick(dir);
  ASSERT_TRUE(r.plots) << "gnuplot is in scripts/packages.txt";
  const std::string html = Read(dir / "index.html");
  const std::regex reference("(?:src|href)=\"([^\"#]+)\"");
  int references = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), reference);
       it != std::sregex_iterator(); ++it, ++references) {
    const fs::path file = dir / (*it)[1].str();
    EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 0) << file;
  }
  EXPECT_EQ(references, 2 * r.figures + r.data_files);  // SVG + PNG per figure, each CSV
  EXPECT_GE(r.figures, 9);
  // summary.json parses and carries the paper's K* (γ = 0.99) and the arm's trial counts.
  simdjson::dom::parser parser;
  const simdjson::dom::element summary = parser.load((dir / "summary.json").string());
  EXPECT_NEAR(double(summary["sections"]["cartpole"]["K1"]), 5.740, 1e-3);
  EXPECT_GT(double(summary["sections"]["arm"]["enac_trials_to_low_cost"]), 0.0);
  EXPECT_TRUE(bool(summary["plots"]));
  fs::remove_all(dir);
}

TEST(Report, ARerunReplacesTheOldReportAndLeavesNothingBesideIt) {
  const fs::path dir = Scratch("rerun");
  Quick(dir);
  // A file the old report listed as its own and the new one does not write goes with it.
  std::ofstream(dir / "fig0_retired.csv") << "from an older report";
  std::ofstream(dir / kReportMarker, std::ios::app) << "fig0_retired.csv\n";
  Quick(dir);
  EXPECT_FALSE(fs::exists(dir / "fig0_retired.csv"));
  EXPECT_NE(Read(dir / kReportMarker).find("\nindex.html\n"), std::string::npos);
  ExpectNothingBeside(dir);
  fs::remove_all(dir);
}

TEST(Report, NeverRemovesAFileItDidNotWrite) {
  const fs::path dir = Scratch("foreign");
  Quick(dir);
  const std::string before = Read(dir / "index.html");
  std::ofstream(dir / "thesis.txt") << "chapter 1";
  EXPECT_NE(testing::RefusalOf([&] { Quick(dir); }).find("holds thesis.txt"), std::string::npos);
  EXPECT_EQ(Read(dir / "thesis.txt"), "chapter 1");
  EXPECT_EQ(Read(dir / "index.html"), before);
  // The same beside an earlier natgrad's report (its three files, no marker): the files are
  // judged against the new report's once it is written, and the old report stays.
  const fs::path earlier = Scratch("earlier_foreign");
  fs::create_directory(earlier);
  for (const char* name : {"index.html", "summary.json", "fig1_cost.csv", "thesis.txt"}) {
    std::ofstream(earlier / name) << "x";
  }
  EXPECT_NE(testing::RefusalOf([&] { Quick(earlier); }).find("holds thesis.txt"),
            std::string::npos);
  EXPECT_EQ(Read(earlier / "thesis.txt"), "x");
  EXPECT_EQ(Read(earlier / "index.html"), "x");
  for (const fs::path& p : {dir, earlier}) ExpectNothingBeside(p);
  for (const fs::path& p : {dir, earlier}) fs::remove_all(p);
}

TEST(Report, AFailedRunKeepsTheOldReportAndLeavesNoStaging) {
  const fs::path dir = Scratch("failed");
  Quick(dir);
  const std::string before = Read(dir / "index.html");
  // A gnuplot that answers --version but fails on every figure.
  const fs::path broken = Scratch("broken_gnuplot");
  std::ofstream(broken) << "#!/bin/sh\n[ \"$1\" = --version ] && exit 0\necho 'error' && exit 1\n";
  fs::permissions(broken, fs::perms::owner_all);
  ASSERT_EQ(setenv("NATGRAD_GNUPLOT", broken.c_str(), 1), 0);
  EXPECT_THROW(Quick(dir), std::runtime_error);
  unsetenv("NATGRAD_GNUPLOT");
  EXPECT_EQ(Read(dir / "index.html"), before);
  ExpectNothingBeside(dir);
  fs::remove_all(dir);
  fs::remove(broken);
}

TEST(Report, ReplacesOnlyAReportOrAnEmptyDirectory) {
  const fs::path file = Scratch("a_file"), notes = Scratch("notes"), empty = Scratch("empty");
  std::ofstream(file) << "x";
  fs::create_directory(notes);
  std::ofstream(notes / "thesis.txt") << "chapter 1";
  fs::create_directory(empty);
  EXPECT_THROW(Quick(file), std::invalid_argument);
  EXPECT_THROW(Quick(notes), std::invalid_argument);
  EXPECT_EQ(Read(file), "x");
  EXPECT_EQ(Read(notes / "thesis.txt"), "chapter 1");
  Quick(empty);
  EXPECT_TRUE(fs::exists(empty / kReportMarker));
  // A report written before the marker existed is still a report.
  const fs::path earlier = Scratch("earlier");
  fs::create_directory(earlier);
  for (const char* name : {"index.html", "summary.json", "fig1_cost.csv"}) {
    std::ofstream(earlier / name) << "x";
  }
  Quick(earlier);
  EXPECT_TRUE(fs::exists(earlier / kReportMarker));
  fs::remove_all(earlier);
  for (const fs::path& p : {file, notes, empty}) ExpectNothingBeside(p);
  for (const fs::path& p : {file, notes, empty}) fs::remove_all(p);
}

TEST(Report, OneSeedGivesTheSameDataWhateverTheThreadCount) {
  const fs::path one = Scratch("threads1"), two = Scratch("threads2");
  omp_set_num_threads(1);
  Quick(one);
  omp_set_num_threads(2);
  Quick(two);
  int compared = 0;
  for (const auto& entry : fs::directory_iterator(one)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".csv" && name != "summary.json") continue;
    EXPECT_EQ(Read(entry.path()), Read(two / name)) << name;
    ++compared;
  }
  EXPECT_GE(compared, 10);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(Report, WithoutGnuplotItStillWritesCsvAndJsonAndSaysPlotsWereSkipped) {
  const fs::path dir = Scratch("no_gnuplot");
  ASSERT_EQ(setenv("NATGRAD_GNUPLOT", "/nonexistent/gnuplot", 1), 0);
  const ReportResult r = Quick(dir);
  unsetenv("NATGRAD_GNUPLOT");
  EXPECT_FALSE(r.plots);
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "fig2c_cost.csv"));
  EXPECT_FALSE(fs::exists(dir / "fig2c_cost.svg"));
  EXPECT_NE(Read(dir / "index.html").find("plots were skipped"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Report, ABadJunitFileLeavesNoReportAndNoStagingBehind) {
  const fs::path dir = Scratch("bad_junit");
  std::ostringstream progress;
  ReportOptions o;
  o.out_dir = dir.string();
  o.quick = true;
  o.tests_junit = "/nonexistent/junit.xml";
  EXPECT_THROW(WriteReport(o, progress, false), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir));
  ExpectNothingBeside(dir);
}

TEST(Report, RefusesADirectoryItCannotCreate) {
  std::ostringstream progress;
  ReportOptions o;
  o.out_dir = "/proc/natgrad_cannot_be_here";
  EXPECT_THROW(WriteReport(o, progress, false), std::invalid_argument);
}

void ExpectCounts(const SuiteResults& r, int tests, int passed, int failed, int not_run) {
  EXPECT_EQ(r.tests, tests);
  EXPECT_EQ(r.passed, passed);
  EXPECT_EQ(r.failed, failed);
  EXPECT_EQ(r.not_run, not_run);
}

TEST(ReadCtestJunit, CountsTestsAndFailures) {
  const fs::path file = Scratch("junit.xml");
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="Linux" tests="3" failures="1" time="2.5">
  <testcase name="a" status="run" time="1"><properties><property name="labels" value="fast;statistical"/></properties></testcase>
  <testcase name="b" status="run" time="1"><properties><property name="labels" value="fast"/></properties></testcase>
  <testcase name="c" status="fail" time="0.5"><properties><property name="labels" value="fast;statistical"/></properties><failure message="Failed"/></testcase>
</testsuite>)";
  const SuiteResults r = ReadCtestJunit(file.string());
  ExpectCounts(r, 3, 2, 1, 0);
  EXPECT_DOUBLE_EQ(r.seconds, 2.5);
  fs::remove(file);
  EXPECT_THROW(ReadCtestJunit("/nonexistent/junit.xml"), std::invalid_argument);
}

// What CTest writes for a test it did not run: neither passed nor failed.
TEST(ReadCtestJunit, CountsTestsNotRunApart) {
  const fs::path file = Scratch("junit_not_run.xml");
  std::ofstream(file) << R"(<testsuite tests="3" time="1">
  <testcase name="a" status="run"/><testcase name="b" status="notrun"/>
  <testcase name="c" status="disabled"/></testsuite>)";
  ExpectCounts(ReadCtestJunit(file.string()), 3, 1, 0, 2);
  fs::remove(file);
}

TEST(ReadCtestJunit, RefusesWhatCtestDoesNotWrite) {
  const fs::path file = Scratch("junit_bad.xml");
  const auto refusal = [&](const std::string& text) {
    std::ofstream(file) << text;
    return testing::RefusalOf([&] { ReadCtestJunit(file.string()); });
  };
  const std::string one = R"(<testcase name="a" status="run"/>)";
  for (const char* time : {"nan", "inf", "-5", "1x"}) {
    EXPECT_NE(refusal("<testsuite time=\"" + std::string(time) + "\">" + one + "</testsuite>")
                  .find("must be a finite number of seconds >= 0"),
              std::string::npos)
        << time;
  }
  EXPECT_NE(refusal("<testsuite time=\"1\"></testsuite>").find("an empty suite"),
            std::string::npos);
  // GoogleTest's own XML: <testsuites> at the root, statuses CTest does not write.
  EXPECT_NE(refusal(R"(<testsuites><testsuite><testcase status="run" result="completed"/>)"
                    "</testsuite></testsuites>")
                .find("no <testsuite> element at the top"),
            std::string::npos);
  EXPECT_NE(refusal(R"(<testsuite><testcase status="passed"/></testsuite>)")
                .find("status \"passed\", not one of CTest's"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"(<testsuite tests="5">)" + one + "</testsuite>").find("a truncated or edited"),
      std::string::npos);
  EXPECT_NE(refusal("<testsuite>" + one + "</testsuite><testsuite>" + one + "</testsuite>")
                .find("more than one root"),
            std::string::npos);
  fs::remove(file);
}

}  // namespace report_test
}  // namespace natgrad::app::report
