#include "app/report/html_page.h"

#include <sstream>

namespace natgrad::app::report {

std::string EscapeHtml(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string HtmlPage(const std::vector<ReportSection>& sections, bool plots,
                     const std::string& generated_by) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<title>natgrad convergence report</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;}\n"
         "figure{margin:1.5em 0;} img{max-width:100%;border:1px solid #ddd;}\n"
         "table{border-collapse:collapse;margin:1em 0;} td,th{border:1px solid #bbb;"
         "padding:.3em .6em;text-align:left;}\n.note{background:#fff3cd;padding:.5em;}\n"
         "</style>\n</head>\n<body>\n<h1>natgrad convergence report</h1>\n<p>"
      << EscapeHtml(generated_by)
      << ". Peters, Vijayakumar &amp; Schaal, <i>Reinforcement Learning for Humanoid "
         "Robotics</i>: its figures reproduced; docs/report.md explains how to read them.</p>\n";
  if (!plots) {
    out << "<p class=\"note\" id=\"plots-skipped\">gnuplot was not found: plots were skipped; "
           "every series is in its CSV file.</p>\n";
  }
  out << "<ul>\n";
  for (const ReportSection& s : sections) {
    out << "<li><a href=\"#" << s.id << "\">" << EscapeHtml(s.title) << "</a></li>\n";
  }
  out << "</ul>\n";
  for (const ReportSection& s : sections) {
    out << "<section id=\"" << s.id << "\">\n<h2>" << EscapeHtml(s.title) << "</h2>\n"
        << s.text << "\n";
    for (const Figure& f : s.figures) {
      out << "<figure>\n";
      if (plots) out << "<img src=\"" << f.name << ".svg\" alt=\"" << f.name << "\">\n";
      out << "<figcaption>" << f.caption;
      if (plots) out << " <a href=\"" << f.name << ".png\">PNG</a>";
      out << "</figcaption>\n</figure>\n";
    }
    for (const HtmlTable& t : s.tables) {
      out << "<table>\n<tr>";
      for (const std::string& h : t.header) out << "<th>" << EscapeHtml(h) << "</th>";
      out << "</tr>\n";
      for (const std::vector<std::string>& row : t.rows) {
        out << "<tr>";
        for (const std::string& cell : row) out << "<td>" << EscapeHtml(cell) << "</td>";
        out << "</tr>\n";
      }
      out << "</table>\n";
    }
    if (!s.data.empty()) {
      out << "<p>Data:";
      for (const DataTable& d : s.data) {
        out << " <a href=\"" << d.name << ".csv\">" << d.name << ".csv</a>";
      }
      out << "</p>\n";
    }
    out << "</section>\n";
  }
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace natgrad::app::report
