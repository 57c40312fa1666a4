// Figure 1: the expected cost J(k, σ) of a scalar LQ problem, x' = x + u + w,
// c = x² + u², γ = 0.9, u ~ N(kx, σ²), with the descent directions of the vanilla gradient
// −∇J and of the natural gradient −F⁻¹∇J over it, both in (k, σ) coordinates (the natural
// gradient of θ = (k, η) mapped by dσ = σ'(η)dη) and drawn at unit length.
#ifndef NATGRAD_APP_REPORT_LANDSCAPE_SECTION_H_
#define NATGRAD_APP_REPORT_LANDSCAPE_SECTION_H_

#include "app/report/report_options.h"
#include "app/report/report_section.h"

namespace natgrad::app::report {

ReportSection LandscapeSection(const ReportOptions& options);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_LANDSCAPE_SECTION_H_
