// NMEA 0183 sentence parsers (NMEA 0183 v4.11; field layouts as in the
// "NMEA Revealed" reference by E. S. Raymond): GGA, RMC, VTG, GST, GSA, ZDA,
// GLL, GNS of any talker (GP, GN, GL, GA, ...). Input: a whole sentence as the lexer
// found it ("$GPGGA,...*hh\r\n", checksum already verified). Angles are
// returned in radians, speeds in m/s, times of day in ms.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/samples.h"

namespace navd::drv::gps {

enum class NmeaType : std::uint8_t { Other, Gga, Rmc, Vtg, Gst, Gsa, Zda, Gll, Gns };
constexpr int kNmeaTypes = 9;

struct NmeaDate {
  int year = 0, month = 0, day = 0;
};

struct NmeaSentence {
  NmeaType type = NmeaType::Other;
  char talker[3] = {0, 0, 0};
  bool has_tod = false;
  std::int64_t tod_ms = 0;  // UTC time of day
  bool has_date = false;    // RMC, ZDA
  NmeaDate date;
  bool has_position = false;  // GGA, RMC, GLL, GNS
  double lat_rad = 0.0, lon_rad = 0.0;
  GpsFix fix = GpsFix::None;  // GGA quality; RMC/GLL status and mode; GNS modes; GSA type 1 -> None
  bool fix_valid = false;     // whether `fix` was stated by this sentence
  // GGA, GNS
  bool has_alt = false, has_geoid_sep = false;
  double alt_msl_m = 0.0, geoid_sep_m = 0.0;
  int num_sv = -1;
  double hdop = -1.0;  // GGA, GSA
  // RMC, VTG: has_speed alone when the course is empty
  bool has_speed = false, has_velocity = false;
  double speed_mps = 0.0, course_rad = 0.0;
  // GST
  bool has_sigma = false;
  double sigma_lat_m = 0.0, sigma_lon_m = 0.0, sigma_alt_m = 0.0;
  // GSA
  double pdop = -1.0, vdop = -1.0;
};

/// Parses a sentence; false (out untouched in meaning) when it is not one of
/// the eight types or a field that its type needs is malformed.
bool parse_nmea(const std::uint8_t* data, std::size_t size, NmeaSentence& out);

}  // namespace navd::drv::gps
