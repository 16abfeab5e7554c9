// Geodetic coordinates and the local north-east-down frame on WGS84. The
// conversions to and from ECEF are in geodesy/wgs84.h.
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace navd {

/// Geodetic coordinates on WGS84: latitude and longitude in rad, height above
/// the ellipsoid in m.
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;
};

namespace earth {

/// C_n_e: rotates local NED coordinates at (lat, lon) to ECEF. Columns: the
/// north, east and down unit vectors in ECEF (Groves, "Principles of GNSS,
/// Inertial, and Multisensor Integrated Navigation Systems", 2nd ed., eq. 2.150).
inline Eigen::Matrix3d C_n_e(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d C;
  C << -sl * co, -so, -cl * co,
       -sl * so,  co, -cl * so,
        cl,      0.0, -sl;
  return C;
}

}  // namespace earth
}  // namespace navd
