// Figures 2(b) and 2(c): the paper's cart-pole experiment at γ = 0.99 (the γ of its K*, see
// docs/conventions.md) with deterministic transitions, where NAC's critic is exact
// (docs/learners.md): NAC (Table 1) and, updating at NAC's update times, the true vanilla
// (α = 1) and natural gradients, from the paper's 100 random initial policies; plus NAC with
// the paper's transition noise, for the table.
#ifndef NATGRAD_APP_REPORT_CART_POLE_SECTION_H_
#define NATGRAD_APP_REPORT_CART_POLE_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

// Headline keys: J_opt, K1…K4 (K*), nac_fraction, nac_median_minutes, vanilla_fraction,
// vanilla_median_minutes, natural_fraction, natural_median_minutes, noisy_nac_fraction,
// policies, minutes (medians absent where not reached).
ReportSection CartPoleSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_CART_POLE_SECTION_H_
