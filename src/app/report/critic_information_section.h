// NAC's information limit (experiments/critic_information.h): the critic's measured median
// angle at the centre policy against the Gaussian and the resampled predictions, for several
// transition-noise levels, and the information-bound test from the optimum, with the verdict
// in one sentence.
#ifndef NATGRAD_APP_REPORT_CRITIC_INFORMATION_SECTION_H_
#define NATGRAD_APP_REPORT_CRITIC_INFORMATION_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys, per angle level <label> (paper, 0.1x, 0.01x) at the last checkpoint:
// angle_<label>_measured_deg, angle_<label>_gaussian_deg, angle_<label>_resampled_deg; over
// all points angle_points, angle_resampled_inside, angle_gaussian_inside (predictions inside
// the measured median's 95 % interval); per optimum level <label> (paper, 0.01x, 1e-6x)
// optimum_<label>_within, optimum_<label>_runs, optimum_<label>_resampled_share and
// optimum_<label>_gaussian_share; optimum_transitions; information_limited (1 when the
// verdict's rule finds the paper's noise limits NAC by information, else 0).
ReportSection CriticInformationSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_CRITIC_INFORMATION_SECTION_H_
