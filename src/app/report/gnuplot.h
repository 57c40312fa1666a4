// Drawing a Figure with gnuplot (Debian gnuplot-nox): <name>.gp is written beside the data and
// run in that directory, once for <name>.svg and once (replot) for <name>.png (pngcairo). The
// program is `gnuplot`, or $NATGRAD_GNUPLOT if set.
#ifndef NATGRAD_APP_REPORT_GNUPLOT_H_
#define NATGRAD_APP_REPORT_GNUPLOT_H_

#include <filesystem>

#include "app/report/report_section.h"

namespace natgrad::app::report {

// Whether the gnuplot program runs at all.
bool GnuplotAvailable();

// @throws std::runtime_error with gnuplot's messages if it fails on the figure.
void DrawFigure(const std::filesystem::path& directory, const Figure& figure);

}  // namespace natgrad::app::report

#endif  // NATGRAD_APP_REPORT_GNUPLOT_H_
