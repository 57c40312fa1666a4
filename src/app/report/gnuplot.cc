#include "app/report/gnuplot.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/report/child_process.h"
#include "app/report/report_directory.h"

namespace natgrad::app::report {
namespace {

// A figure takes gnuplot about 0.1 s here; a minute means it hangs.
constexpr std::chrono::seconds kFigureTimeLimit{60};

std::string Program() {
  const char* program = std::getenv("NATGRAD_GNUPLOT");
  return program && *program ? program : "gnuplot";
}

}  // namespace

bool GnuplotAvailable() {
  const ChildOutcome run =
      RunChild({Program(), "--version"}, ".", "/dev/null", std::chrono::seconds(10));
  return run.started && run.exit_status == 0;
}

void DrawFigure(const std::filesystem::path& directory, const Figure& figure) {
  const std::string script =
      "set terminal svg size 820,520 dynamic enhanced font 'sans,12' background rgb 'white'\n"
      "set output '" +
      figure.name + ".svg'\n" + figure.script +
      "set terminal pngcairo size 820,520 enhanced font 'sans,10'\n"
      "set output '" +
      figure.name + ".png'\nreplot\nunset output\n";
  WriteReportFile(directory / (figure.name + ".gp"), script);
  const std::filesystem::path log = directory / (figure.name + ".log");
  const ChildOutcome run =
      RunChild({Program(), figure.name + ".gp"}, directory, log, kFigureTimeLimit);
  std::ifstream messages(log);
  std::stringstream text;
  text << messages.rdbuf();
  if (!run.started || run.exit_status != 0 || text.str().find("rror") != std::string::npos) {
    throw std::runtime_error("gnuplot " +
                             std::string(!run.started    ? "could not be started"
                                         : run.timed_out ? "was stopped after 60 s"
                                                         : "failed") +
                             " on " + figure.name + ".gp: " + text.str());
  }
  std::filesystem::remove(log);
}

}  // namespace natgrad::app::report
