// An epoch as one gpsd-style TPV JSON line (docs/gps.md, navtool decode):
// what `navtool decode` prints and its benchmark measures. Numbers are
// written by scaling to an integer (printf's "%.Nf" but several times
// faster); the last digit may differ from printf's only for a value within
// a few ulp of a rounding tie.
#pragma once

#include <cstddef>

#include "drivers/gps/gps_epoch.h"

namespace navd::drv::gps {

constexpr std::size_t kMaxTpvChars = 1024;

/// Writes the line, '\n' included, into buf (at least kMaxTpvChars); returns its length.
std::size_t format_tpv(const GpsEpoch& e, char* buf);

}  // namespace navd::drv::gps
