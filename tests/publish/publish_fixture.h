// A navigation solution with known values, and the GPS time of a known UTC
// instant, for the publishing tests.
#pragma once

#include <cmath>

#include "core/units.h"
#include "drivers/gps/gps_time.h"
#include "filter/state_layout.h"
#include "geodesy/wgs84.h"
#include "runtime/nav_report.h"

namespace navd::test {

inline Solution known_solution(NavStatus status = NavStatus::Aided) {
  Solution s;
  s.t_ns = 123'456'789'000;
  s.status = status;
  s.position = {48.137154 * kDegToRad, -11.575382 * kDegToRad, 519.25};
  s.r_e_m = earth::geodetic_to_ecef(s.position);
  s.v_n_mps = {-3.0, -4.0, 0.5};              // track 233.13 deg, speed 5, climb -0.5
  s.rpy_rad = {2.0 * kDegToRad, -1.5 * kDegToRad, -90.0 * kDegToRad};  // heading 270
  s.sigma_r_n_m = {0.8, 0.6, 1.5};
  s.sigma_v_n_mps = {0.05, 0.04, 0.07};
  s.sigma_rpy_rad = {0.1 * kDegToRad, 0.2 * kDegToRad, 0.9 * kDegToRad};
  return s;
}

/// 2026-12-17T06:30:15.250Z with 18 leap seconds.
inline runtime::GpsTime known_time() {
  runtime::GpsTime t;
  t.valid = true;
  t.leap_s = 18;
  t.gps_ns = drv::gps::utc_to_gps_ns(drv::gps::days_from_civil(2026, 12, 17),
                                     (6 * 3600 + 30 * 60 + 15) * 1000 + 250, 18);
  return t;
}

}  // namespace navd::test
