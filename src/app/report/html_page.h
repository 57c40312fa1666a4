// The report's index.html: self-contained (no script, no network), every figure an <img> of
// its SVG beside the file, with links to its PNG and CSV data; or, without plots, the CSV links
// and a note that plots were skipped.
#ifndef NATGRAD_APP_REPORT_HTML_PAGE_H_
#define NATGRAD_APP_REPORT_HTML_PAGE_H_

#include <string>
#include <vector>

#include "app/report/report_section.h"

namespace natgrad::app::report {

// &, <, >, " escaped.
std::string EscapeHtml(const std::string& text);

std::string HtmlPage(const std::vector<ReportSection>& sections, bool plots,
                     const std::string& generated_by);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_HTML_PAGE_H_
