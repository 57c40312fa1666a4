// An angle sweep (experiments/angle_sweep.h) as a report data table: one row per size, the
// size and then each estimator's median angle, columns "<estimator>_deg".
#ifndef NATGRAD_APP_REPORT_ANGLE_TABLE_H_
#define NATGRAD_APP_REPORT_ANGLE_TABLE_H_

#include <string>

#include "app/experiments/angle_sweep.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

DataTable AngleTable(const std::string& name, const std::string& size_column,
                     const AngleSweep& sweep);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_ANGLE_TABLE_H_
