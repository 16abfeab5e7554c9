#include "geodesy/wgs84.h"

#include <GeographicLib/Geocentric.hpp>

#include "core/units.h"

namespace navd::earth {

Eigen::Vector3d geodetic_to_ecef(const Geodetic& g) {
  Eigen::Vector3d r;
  GeographicLib::Geocentric::WGS84().Forward(g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m,
                                             r.x(), r.y(), r.z());
  return r;
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& r_e_m) {
  double lat, lon, h;
  GeographicLib::Geocentric::WGS84().Reverse(r_e_m.x(), r_e_m.y(), r_e_m.z(), lat, lon, h);
  return {lat * kDegToRad, lon * kDegToRad, h};
}

}  // namespace navd::earth
