// The paper's footnote 2 (Baxter et al.: on a three-state, two-action MDP with γ = 0.95 about
// 1000 samples give a policy-gradient estimate within 45° of the true gradient; Gullapalli's
// estimator fewer than 20): the samples (transitions) each estimator of the library needs
// before its median angle to the exact target falls below 45°, measured by
// experiments/footnote_two.h, with the paper's figures beside them.
#ifndef NATGRAD_APP_REPORT_FOOTNOTE_TWO_SECTION_H_
#define NATGRAD_APP_REPORT_FOOTNOTE_TWO_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys: <estimator>_samples_to_45deg (absent when never within 45°) and, for each
// GPOMDP β, <estimator>_exact_deg, the angle of ∇_βη to ∇η.
ReportSection FootnoteTwoSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_FOOTNOTE_TWO_SECTION_H_
