#include "app/report/angle_table.h"

namespace natgrad::app::report {

DataTable AngleTable(const std::string& name, const std::string& size_column,
                     const AngleSweep& sweep) {
  DataTable table{name, {size_column}, {}, 0};
  for (const std::string& estimator : sweep.estimators) table.columns.push_back(estimator + "_deg");
  for (std::size_t i = 0; i < sweep.sizes.size(); ++i) {
    std::vector<double> row{static_cast<double>(sweep.sizes[i])};
    row.insert(row.end(), sweep.median_degrees[i].begin(), sweep.median_degrees[i].end());
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace natgrad::app::report
