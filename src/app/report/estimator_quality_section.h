// Estimator quality: the median angle between each episodic estimator's estimate and what it
// estimates against the number of episodes, on the cart-pole and the reaching task
// (experiments/estimator_quality.h), and the fewest episodes whose median angle is within 45°.
#ifndef NATGRAD_APP_REPORT_ESTIMATOR_QUALITY_SECTION_H_
#define NATGRAD_APP_REPORT_ESTIMATOR_QUALITY_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys: <problem>_<estimator>_episodes_to_45deg (absent when never within 45°).
ReportSection EstimatorQualitySection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_ESTIMATOR_QUALITY_SECTION_H_
