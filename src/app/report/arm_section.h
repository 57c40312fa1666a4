// Figure 3(a): eNAC against episodic REINFORCE on the arm's reaching task (section 4.2,
// docs/dmp.md): the cost against trials over seeds (median and interquartile band), run 0's
// initial and learned joint trajectories, and the hand's path as executed in MuJoCo.
#ifndef NATGRAD_APP_REPORT_ARM_SECTION_H_
#define NATGRAD_APP_REPORT_ARM_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys: enac_trials_to_low_cost, enac_trials_to_converged, reinforce_trials_to_low_cost
// (absent when not reached), reinforce_trials, runs, tracking_error_rad, hand_miss_m.
ReportSection ArmSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_ARM_SECTION_H_
