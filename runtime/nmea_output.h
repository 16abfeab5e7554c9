// navd's solution as the NMEA 0183 sentences a GNSS/INS receiver sends
// (NMEA 0183 v4.11; docs/status.md): GGA, RMC, VTG, HDT and GST, so chart
// plotters, OpenCPN and loggers take it as they would a receiver's.
//
// The mode maps to the fix fields as integrated receivers do: aided is a
// GPS fix (GGA quality 1, mode indicator A), coasting and degraded are dead
// reckoning (quality 6, mode E), aligning is no fix (quality 0, RMC status V,
// mode N, and no heading sentence). Altitude is the ellipsoidal height with a
// geoid separation of 0: navd carries no geoid model. Without GPS time the
// time and date fields are empty.
#pragma once

#include <cstddef>

#include "filter/solution.h"
#include "runtime/nav_report.h"

namespace navd::runtime {

struct NmeaOutputConfig {
  char talker[3] = {'G', 'N', '\0'};  // two letters
  bool gga = true, rmc = true, vtg = true, hdt = true, gst = true;
};

/// Sets the talker; throws std::invalid_argument unless it is two upper-case letters.
void set_talker(NmeaOutputConfig& c, const char* talker);

/// Writes the enabled sentences of `s`, each "$...*hh\r\n", into buf; returns
/// the bytes written, or 0 when they do not fit (512 bytes suffice). Does not
/// allocate.
std::size_t encode_nmea_sentences(const Solution& s, const GpsTime& t, const NmeaOutputConfig& c,
                                  char* buf, std::size_t capacity);

/// GST's error ellipse of the horizontal position: one-sigma semi-major and
/// semi-minor axes (m) and the orientation of the semi-major axis (deg from
/// true north, [0, 180)), from the north-east block of P_nav_n, or from the
/// sigmas when the covariance is not given (all zero).
struct ErrorEllipse {
  double major_m = 0.0, minor_m = 0.0, orientation_deg = 0.0;
};
ErrorEllipse horizontal_error_ellipse(const Solution& s);

}  // namespace navd::runtime
