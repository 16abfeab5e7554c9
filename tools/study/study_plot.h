// The study's PNG figures (gnuplot, as navtool eval --plot), one per figure
// of the paper: DIR/fig6_static_attitude.png, fig7_biases.png,
// fig8_heading.png, fig9_drive_attitude.png (docs/study.md).
#pragma once

#include <string>
#include <vector>

#include "tools/study/study_run.h"

namespace navd::study {

/// Writes the four figures into dir and returns their paths. Throws
/// std::runtime_error if gnuplot is missing (Debian gnuplot-nox) or fails.
std::vector<std::string> plot_study(const ScenarioRun& static_run, const ScenarioRun& drive,
                                    const std::string& dir);

}  // namespace navd::study
