// PNG of `navtool obs --plot`: the info-form singular values of every window,
// largest first, on a log scale (gnuplot through tools/post/gnuplot.h).
#pragma once

#include <string>

#include "tools/obs/observability_run.h"

namespace navd::obs {

/// Writes DIR/obs_singular_values.png. Throws std::runtime_error when gnuplot
/// is missing or fails.
void plot_singular_values(const ObsResult& r, const std::string& dir);

}  // namespace navd::obs
