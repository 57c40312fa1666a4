// Why NAC misses the paper's figures on the noisy cart-pole (docs/learners.md): the angle in
// the Fisher metric between LSTD-Q's w and the exact compatible weights, with the actor frozen
// at each of the paper's initial policies, against the transitions spent; and the angle
// between NAC's actual gain steps and the true natural descent direction in the 10-minute
// experiment, at transition noise 1, 0.1, 0.01 and 0 times the paper's (γ = 0.99).
#ifndef NATGRAD_REPORT_NAC_DIAGNOSTICS_SECTION_H_
#define NATGRAD_REPORT_NAC_DIAGNOSTICS_SECTION_H_

#include "natgrad/report/report_options.h"
#include "natgrad/report/report_section.h"

namespace natgrad::report {

// Headline keys, per noise label (paper, 0.1x, 0.01x, none):
// critic_<label>_median_deg and critic_<label>_within_45deg_share at the last checkpoint
// (critic_transitions of them: 36 000, the 10-minute budget, or 3 000 with --quick; paper,
// 0.01x and none only);
// steps_<label>_median_deg, steps_<label>_median_fisher_length (the gain step's length in
// the exact F) and steps_<label>_ascent_share over all NAC updates.
ReportSection NacDiagnosticsSection(const ReportOptions& options);

}  // namespace natgrad::report

#endif  // NATGRAD_REPORT_NAC_DIAGNOSTICS_SECTION_H_
