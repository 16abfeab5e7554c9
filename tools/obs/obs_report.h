// The text report of `navtool obs`: per window the info and plain Gramians'
// singular values, rank at the stated tolerance, condition number, the
// weakest directions by state name, and the covariance view per state.
#pragma once

#include <string>

#include "tools/obs/observability_run.h"

namespace navd::obs {

std::string report_text(const ObsResult& r, const ObsOptions& opt);

}  // namespace navd::obs
