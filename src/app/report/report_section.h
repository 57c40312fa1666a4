// The parts a report is made of: data tables (written as CSV), figures drawn by gnuplot from
// those tables, HTML tables, and headline numbers for summary.json. Every report section
// (landscape, cart-pole, arm, estimator quality, paper vs measured, verification) returns one.
#ifndef NATGRAD_APP_REPORT_REPORT_SECTION_H_
#define NATGRAD_APP_REPORT_REPORT_SECTION_H_

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "natgrad/math/quantiles.h"

namespace natgrad::app::report {

// A plotted series: written as <name>.csv with a header row.
struct DataTable {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::size_t block = 0;  // > 0: a blank line after every `block` rows (a grid for gnuplot)

  // "a,b\n1,2\n…" with 17 significant digits; non-finite values as inf/nan.
  std::string Csv() const;
};

// A gnuplot figure: `script` plots from the CSV files of the section's tables; it runs in the
// report directory, sets the separator to ',' and skips each file's header (`skip 1`).
struct Figure {
  std::string name;     // <name>.svg and <name>.png
  std::string caption;  // HTML
  std::string script;
};

// A share in [0, 1] as a whole percentage, "88 %".
std::string Percent(double share);
// An angle given in radians, in degrees with one decimal, "12.3°".
std::string DegreesText(double radians);

struct HtmlTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // cells are HTML-escaped when written
};

struct ReportSection {
  std::string id, title;
  std::string text;  // HTML paragraphs (trusted: written by the library)
  std::vector<DataTable> data;
  std::vector<Figure> figures;
  std::vector<HtmlTable> tables;
  std::map<std::string, double> headline;  // summary.json: section id → {key: value}
};

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_REPORT_SECTION_H_
