#include "drivers/gps/nmea_fields.h"

#include <cmath>
#include <cstdio>

#include "core/units.h"

namespace navd::drv::gps {
namespace {

// (d)ddmm.mmmmmmm,H
int put_angle(char* p, double rad, int deg_digits, char pos, char neg) {
  const std::int64_t u = std::llround(std::abs(rad) * kRadToDeg * 60.0 * 1e7);  // 1e-7 arcmin
  const std::int64_t per_deg = 600000000;
  return std::sprintf(p, "%0*d%02d.%07d,%c", deg_digits, static_cast<int>(u / per_deg),
                      static_cast<int>(u % per_deg / 10000000), static_cast<int>(u % 10000000),
                      rad < 0 ? neg : pos);
}

}  // namespace

NmeaTime nmea_utc(std::int64_t gps_ns, int leap_s) {
  const std::int64_t cs = static_cast<std::int64_t>(
      std::floor(static_cast<double>(gps_ns_to_unix_ns(gps_ns, leap_s)) / 1e7 + 0.5));
  return {civil_from_days(cs / 8640000), cs % 8640000};
}

int put_nmea_tod(char* p, std::int64_t cs) {
  return std::sprintf(p, "%02d%02d%02d.%02d", static_cast<int>(cs / 360000),
                      static_cast<int>(cs / 6000 % 60), static_cast<int>(cs / 100 % 60),
                      static_cast<int>(cs % 100));
}

int put_nmea_lat_lon(char* p, double lat_rad, double lon_rad) {
  int n = put_angle(p, lat_rad, 2, 'N', 'S');
  p[n++] = ',';
  return n + put_angle(p + n, lon_rad, 3, 'E', 'W');
}

SpeedCourse speed_course(const Eigen::Vector2d& v_ne) {
  double c = std::atan2(v_ne.y(), v_ne.x()) * kRadToDeg;
  if (c < 0.0) c += 360.0;
  return {v_ne.norm() * kMpsToKnot, c};
}

}  // namespace navd::drv::gps
