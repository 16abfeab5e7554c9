// The fields NMEA 0183 sentences share, written as receivers write them:
// UTC time of day, latitude/longitude in degrees and minutes, speed in knots
// and course over ground. Used by the simulator's encoder (gps_encode.h) and
// by navd's NMEA output (runtime/nmea_output.h).
#pragma once

#include <Eigen/Dense>
#include <cstdint>

#include "drivers/gps/gps_time.h"

namespace navd::drv::gps {

constexpr double kMpsToKnot = 3600.0 / 1852.0;

/// UTC of a GPS instant as the date and the centiseconds of the day
/// (NMEA's resolution, rounded to the nearest).
struct NmeaTime {
  CivilDate date;
  std::int64_t tod_cs = 0;
};
NmeaTime nmea_utc(std::int64_t gps_ns, int leap_s);

/// Writes "hhmmss.ss" of a time of day in centiseconds; returns the length.
int put_nmea_tod(char* p, std::int64_t tod_cs);

/// Writes "ddmm.mmmmmmm,H,dddmm.mmmmmmm,H" (1e-7 arc-minute, 0.19 mm) of a
/// latitude and longitude in rad; returns the length.
int put_nmea_lat_lon(char* p, double lat_rad, double lon_rad);

/// Speed over ground (knots) and course over ground (deg true, [0, 360)) of
/// a horizontal velocity, north and east (m/s).
struct SpeedCourse {
  double knots = 0.0, course_deg = 0.0;
};
SpeedCourse speed_course(const Eigen::Vector2d& v_ne_mps);

}  // namespace navd::drv::gps
