// Why NAC misses the paper's figures on the noisy cart-pole (docs/learners.md): the angle in
// the Fisher metric between LSTD-Q's w and the exact compatible weights, with the actor frozen
// at each of the paper's initial policies, against the transitions spent; and the angle
// between NAC's actual gain steps and the true natural descent direction in the 10-minute
// experiment, with the shares within 1 %, 5 % and 10 % of J* and the unstable runs, over a
// sweep of transition noise from the paper's Σ_T down to none (γ = 0.99).
#ifndef NATGRAD_APP_REPORT_NAC_DIAGNOSTICS_SECTION_H_
#define NATGRAD_APP_REPORT_NAC_DIAGNOSTICS_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys: critic_<label>_median_deg and critic_<label>_within_45deg_share at the last
// checkpoint (critic_transitions of them: 36 000, the 10-minute budget, or 3 000 with
// --quick), for the labels paper, 0.01x and none; over the sweep's labels (paper, 1/60x,
// 1e-6x, 1e-8x, 1e-10x, none) steps_<label>_median_deg, steps_<label>_median_fisher_length
// (the gain step's length in the exact F) and steps_<label>_ascent_share over all NAC
// updates, sweep_<label>_within_<1|5|10>pct_share and sweep_<label>_unstable.
ReportSection NacDiagnosticsSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_NAC_DIAGNOSTICS_SECTION_H_
