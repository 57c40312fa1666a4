#include "app/report/report_section.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "natgrad/math/angles.h"

namespace natgrad::app::report {

std::string Percent(double share) {
  return std::to_string(static_cast<int>(100.0 * share + 0.5)) + " %";
}

std::string DegreesText(double radians) {
  char text[24];
  std::snprintf(text, sizeof text, "%.1f°", Degrees(radians));
  return text;
}

std::string DataTable::Csv() const {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<double>& row = rows[r];
    if (block > 0 && r > 0 && r % block == 0) out << '\n';
    for (std::size_t i = 0; i < row.size(); ++i) {
      out << (i ? "," : "");
      if (std::isnan(row[i])) {
        out << "nan";
      } else if (std::isinf(row[i])) {
        out << (row[i] > 0 ? "inf" : "-inf");
      } else {
        out << row[i];
      }
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace natgrad::app::report
