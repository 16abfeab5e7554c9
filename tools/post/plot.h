// PNG plot of the evaluation errors (navtool eval --plot): 3x3 panels of the
// position, velocity and roll/pitch/heading errors against time with the
// solution's +-3 sigma bounds, drawn by gnuplot (pngcairo, else png).
#pragma once

#include <string>

#include "tools/post/eval.h"

namespace navd::post {

/// Writes the plot to png_path. Throws std::runtime_error if gnuplot is not
/// installed (it comes with the Debian package gnuplot-nox) or fails, with
/// gnuplot's own message.
void plot_errors(const EvalResult& result, const std::string& png_path);

/// Runs a gnuplot script (its data inline, e.g. in $name << EOD blocks) that
/// writes png_path; the same errors as plot_errors.
void run_gnuplot(const std::string& script, const std::string& png_path);

/// A string literal for gnuplot: single quotes, a quote doubled.
std::string gp_quote(const std::string& s);

}  // namespace navd::post
