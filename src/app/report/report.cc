#include "app/report/report.h"

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "app/report/arm_section.h"
#include "app/report/cart_pole_section.h"
#include "app/report/critic_information_section.h"
#include "app/report/estimator_quality_section.h"
#include "app/report/footnote_two_section.h"
#include "app/report/gnuplot.h"
#include "app/report/html_page.h"
#include "app/report/landscape_section.h"
#include "app/report/nac_diagnostics_section.h"
#include "app/report/paper_section.h"
#include "app/report/report_directory.h"
#include "natgrad/io/json_writer.h"

namespace natgrad::app::report {
namespace {

namespace fs = std::filesystem;

class Progress {
 public:
  Progress(std::ostream& out, bool terminal, int phases)
      : out_(out), terminal_(terminal), phases_(phases) {}
  void Next(const std::string& phase) {
    ++done_;
    if (terminal_) {
      const int width = 24, filled = width * (done_ - 1) / phases_;
      out_ << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] " << done_
           << "/" << phases_ << " " << phase << "\033[K" << std::flush;
    } else {
      out_ << "natgrad report: [" << done_ << "/" << phases_ << "] " << phase << "\n" << std::flush;
    }
  }
  void Finish() {
    if (terminal_) out_ << "\r[" << std::string(24, '#') << "] done\033[K\n" << std::flush;
  }

 private:
  std::ostream& out_;
  bool terminal_;
  int phases_, done_ = 0;
};

std::string SummaryJson(const ReportOptions& o, const std::vector<ReportSection>& sections,
                        bool plots) {
  std::ostringstream out;
  JsonWriter json(out);
  json.BeginObject()
      .Key("seed")
      .Value(o.seed)
      .Key("quick")
      .Value(o.quick)
      .Key("plots")
      .Value(plots)
      .Key("sections")
      .BeginObject();
  for (const ReportSection& s : sections) {
    json.Key(s.id).BeginObject();
    for (const auto& [key, value] : s.headline) json.Key(key).Value(value);
    json.EndObject();
  }
  json.EndObject().EndObject();
  return out.str();
}

// The sections computed from the experiments, in the page's order, with their phases' names.
struct SectionBuilder {
  const char* phase;
  ReportSection (*build)(const ReportOptions&);
};
constexpr SectionBuilder kBuilders[] = {
    {"figure 1: cost landscape", LandscapeSection},
    {"figure 2: cart-pole, the paper's initial policies", CartPoleSection},
    {"figure 3: motor primitives on the arm", ArmSection},
    {"estimator quality", EstimatorQualitySection},
    {"NAC on the noisy cart-pole", NacDiagnosticsSection},
    {"NAC's information limit", CriticInformationSection},
    {"footnote 2: a three-state MDP", FootnoteTwoSection}};

std::vector<ReportSection> ExperimentSections(const ReportOptions& o, Progress* bar) {
  std::vector<ReportSection> sections;
  for (const auto& [phase, build] : kBuilders) {
    if (bar) bar->Next(phase);
    sections.push_back(build(o));
  }
  return sections;
}

// Every file of the report, into `staging`.
ReportResult WriteInto(const fs::path& staging, const ReportOptions& o,
                       const std::optional<SuiteResults>& suite,
                       const std::optional<SuiteResults>& statistical, std::ostream& progress,
                       bool terminal) {
  const bool plots = GnuplotAvailable();
  Progress bar(progress, terminal, static_cast<int>(std::size(kBuilders)) + 1);
  std::vector<ReportSection> sections = ExperimentSections(o, &bar);
  std::map<std::string, std::map<std::string, double>> headlines;
  for (const ReportSection& s : sections) headlines[s.id] = s.headline;
  sections.push_back(PaperSection(headlines, suite, statistical));

  bar.Next(plots ? "drawing the figures with gnuplot" : "gnuplot not found: plots skipped");
  ReportResult result{"", plots, 0, 0, 0.0};
  for (const ReportSection& s : sections) {
    for (const DataTable& d : s.data) {
      WriteReportFile(staging / (d.name + ".csv"), d.Csv());
      ++result.data_files;
    }
    for (const Figure& f : s.figures) {
      if (plots) DrawFigure(staging, f);
      ++result.figures;
    }
  }
  WriteReportFile(staging / "summary.json", SummaryJson(o, sections, plots));
  WriteReportFile(
      staging / "index.html",
      HtmlPage(sections, plots,
               "natgrad report, seed " + std::to_string(o.seed) +
                   (o.quick ? ", quick mode (small runs: not the paper's sizes)" : "")));

  bar.Finish();
  return result;
}

}  // namespace

ReportResult WriteReport(const ReportOptions& o, std::ostream& progress, bool terminal) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<SuiteResults> suite, statistical;
  if (!o.tests_junit.empty()) suite = ReadCtestJunit(o.tests_junit);
  if (!o.statistical_junit.empty()) statistical = ReadCtestJunit(o.statistical_junit);
  StagedReportDirectory directory(o.out_dir);
  ReportResult result = WriteInto(directory.staging(), o, suite, statistical, progress, terminal);
  directory.Commit();
  result.directory = directory.target().string();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

void ComputeReport(const ReportOptions& options) { ExperimentSections(options, nullptr); }

}  // namespace natgrad::app::report
